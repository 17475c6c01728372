#include "foothold/terrain/ground_primitive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kTolerance = 1e-12;  // [m]
constexpr double kRes = 0.005;        // [m]
constexpr int kCentre = 50;           // centre cell of the 101 x 101 test grid
constexpr double kPi = std::numbers::pi;

GridGeometry testGeometry() {
  GridGeometry g;
  g.rows = 2 * kCentre + 1;
  g.cols = 2 * kCentre + 1;
  g.resolution = kRes;
  return g;  // origin (0, 0): the centre cell is at (0.25, 0.25)
}

PrimitiveSpec specOf(PrimitiveKind kind, double height, double yaw) {
  PrimitiveSpec spec;
  spec.kind = kind;
  spec.height = height;
  spec.yaw = yaw;
  spec.centre = {kCentre * kRes, kCentre * kRes};
  return spec;
}

// Height of the cell di rows and dj columns away from the centre cell.
double at(const HeightGrid& grid, int di, int dj) {
  return grid(kCentre + di, kCentre + dj);
}

TEST(GroundPrimitive, FlatIsAllZeroWhateverItsHeightAndYaw) {
  const HeightGrid grid =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kFlat, 0.04, 1.0));
  for (double z : grid.values())
    ASSERT_EQ(z, 0.0);
}

TEST(GroundPrimitive, SlopeHasGradientHeightOverRunAlongTheYaw) {
  const double h = 0.03;
  const double run = defaultPrimitiveSize(PrimitiveKind::kSlope);
  for (double yaw_deg : {0.0, 30.0, 90.0, 135.0, 250.0}) {
    const double yaw = yaw_deg * kPi / 180.0;
    const HeightGrid grid =
        generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kSlope, h, yaw));
    EXPECT_NEAR(at(grid, 0, 0), h / 2, kTolerance) << yaw_deg;
    // Central differences on cells whose stencil lies on the incline.
    int checked = 0;
    for (int di = -6; di <= 6; ++di) {
      for (int dj = -6; dj <= 6; ++dj) {
        const double u = (std::cos(yaw) * dj + std::sin(yaw) * di) * kRes;
        if (std::abs(u) > run / 2 - 2 * kRes) continue;
        const double gx = (at(grid, di, dj + 1) - at(grid, di, dj - 1)) / (2 * kRes);
        const double gy = (at(grid, di + 1, dj) - at(grid, di - 1, dj)) / (2 * kRes);
        EXPECT_NEAR(gx, h / run * std::cos(yaw), 1e-9) << yaw_deg << " at " << di << "," << dj;
        EXPECT_NEAR(gy, h / run * std::sin(yaw), 1e-9) << yaw_deg << " at " << di << "," << dj;
        ++checked;
      }
    }
    EXPECT_GT(checked, 50);
    // Beyond the ramp: level at h uphill, at 0 downhill.
    const int far_i = static_cast<int>(std::lround(std::sin(yaw) * 20));
    const int far_j = static_cast<int>(std::lround(std::cos(yaw) * 20));
    EXPECT_NEAR(at(grid, far_i, far_j), h, kTolerance) << yaw_deg;
    EXPECT_NEAR(at(grid, -far_i, -far_j), 0.0, kTolerance) << yaw_deg;
  }
}

TEST(GroundPrimitive, StepEdgeIsHighAtTheCentreAndFallsOffBeyondTheEdgeLine) {
  const double h = 0.02;
  // Default edge offset 0.01 m = 2 cells: the edge line is at column +2.
  const HeightGrid grid =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kStepEdge, h, 0.0));
  EXPECT_EQ(at(grid, 0, 0), h);
  EXPECT_EQ(at(grid, 7, 1), h);
  EXPECT_EQ(at(grid, -3, -40), h);
  EXPECT_EQ(at(grid, 0, 2), 0.0) << "a cell on the edge line is beyond it";
  EXPECT_EQ(at(grid, 9, 3), 0.0);
  EXPECT_EQ(at(grid, 0, 50), 0.0);
  // Every cell agrees with the closed form p = h if u < s else 0.
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j) {
      ASSERT_EQ(grid(i, j), j - kCentre < 2 ? h : 0.0) << i << "," << j;
    }
  }
}

TEST(GroundPrimitive, StepBaseIsLowAtTheCentreWithAWallBeyondTheLine) {
  const double h = 0.04;
  const HeightGrid grid =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kStepBase, h, kPi / 2));
  // Yaw 90°: the wall rises beyond the line two rows up from the centre.
  EXPECT_EQ(at(grid, 0, 0), 0.0);
  EXPECT_EQ(at(grid, 1, -5), 0.0);
  EXPECT_EQ(at(grid, 2, 0), h);
  EXPECT_EQ(at(grid, 30, 30), h);
  EXPECT_EQ(at(grid, -30, 30), 0.0);
}

TEST(GroundPrimitive, StepEdgeAndStepBaseAreTheSameCliffSeenFromEitherSide) {
  // step-base at yaw 0 is step-edge at yaw 180° with the edge moved from u = -s
  // to u = +s: they agree everywhere except on the 2s-wide band between.
  const double h = 0.03;
  const HeightGrid base =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kStepBase, h, 0.0));
  const HeightGrid edge =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kStepEdge, h, kPi));
  for (int j = 0; j < base.cols(); ++j) {
    const int dj = j - kCentre;
    const bool between = dj > -2 && dj < 2;
    EXPECT_EQ(base(kCentre, j) == edge(kCentre, j), !between) << dj;
  }
}

TEST(GroundPrimitive, HoleIsACylindricalPitOfTheGivenRadius) {
  const double h = 0.03;
  PrimitiveSpec spec = specOf(PrimitiveKind::kHole, h, 0.7);
  spec.size = 0.02;  // 4 cells
  const HeightGrid grid = generatePrimitiveTerrain(testGeometry(), spec);
  EXPECT_EQ(at(grid, 0, 0), -h);
  EXPECT_EQ(at(grid, 0, 3), -h);
  EXPECT_EQ(at(grid, 2, -3), -h);  // r = 1.80 cm
  EXPECT_EQ(at(grid, -4, 0), -h) << "a cell on the rim is inside the pit";
  EXPECT_EQ(at(grid, 0, 5), 0.0);
  EXPECT_EQ(at(grid, 3, 3), 0.0);  // r = 2.12 cm
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j) {
      const double r = std::hypot(i - kCentre, j - kCentre) * kRes;
      ASSERT_EQ(grid(i, j), r <= 0.02 + 1e-9 ? -h : 0.0) << i << "," << j;
    }
  }
}

TEST(GroundPrimitive, HillIsARaisedCosineBump) {
  const double h = 0.04;
  const double s = defaultPrimitiveSize(PrimitiveKind::kHill);  // 0.04 m = 8 cells
  const HeightGrid grid =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kHill, h, 0.3));
  EXPECT_NEAR(at(grid, 0, 0), h, kTolerance);
  EXPECT_NEAR(at(grid, 0, 4), h / 2, kTolerance);  // r = s/2
  EXPECT_NEAR(at(grid, -4, 0), h / 2, kTolerance);
  EXPECT_EQ(at(grid, 0, 8), 0.0);  // r = s
  EXPECT_EQ(at(grid, 6, 6), 0.0);
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j) {
      const double r = std::hypot(i - kCentre, j - kCentre) * kRes;
      const double expected = r < s ? h * (1 + std::cos(kPi * r / s)) / 2 : 0.0;
      ASSERT_NEAR(grid(i, j), expected, kTolerance) << i << "," << j;
    }
  }
}

TEST(GroundPrimitive, RidgeIsARoofWhoseCrestRunsThroughTheCentre) {
  const double h = 0.02;
  const HeightGrid grid =
      generatePrimitiveTerrain(testGeometry(), specOf(PrimitiveKind::kRidge, h, 0.0));
  // Width 0.06 m = 12 cells: crest at column 0, feet at columns ±6.
  for (int di : {-50, -3, 0, 17, 50}) {
    EXPECT_NEAR(at(grid, di, 0), h, kTolerance);
    EXPECT_NEAR(at(grid, di, 3), h / 2, kTolerance);
    EXPECT_NEAR(at(grid, di, -3), h / 2, kTolerance);
    EXPECT_NEAR(at(grid, di, 6), 0.0, kTolerance);
    EXPECT_EQ(at(grid, di, -20), 0.0);
  }
}

TEST(GroundPrimitive, RotatingByNinetyDegreesRotatesTheGrid) {
  for (PrimitiveKind kind : kGroundPrimitives) {
    for (double base_yaw : {0.0, 0.4}) {
      const HeightGrid a = generatePrimitiveTerrain(testGeometry(), specOf(kind, 0.03, base_yaw));
      const HeightGrid b =
          generatePrimitiveTerrain(testGeometry(), specOf(kind, 0.03, base_yaw + kPi / 2));
      double largest = 0.0;
      for (int di = -kCentre; di <= kCentre; ++di) {
        for (int dj = -kCentre; dj <= kCentre; ++dj) {
          // B(d) = A(R(-90°) d): (dx, dy) -> (dy, -dx).
          ASSERT_NEAR(b(kCentre + di, kCentre + dj), a(kCentre - dj, kCentre + di), 1e-12)
              << toString(kind) << " yaw " << base_yaw << " at " << di << "," << dj;
          largest = std::max(largest, std::abs(a(kCentre + di, kCentre + dj)));
        }
      }
      if (kind != PrimitiveKind::kFlat) {
        EXPECT_GT(largest, 0.02) << toString(kind);
      }
    }
  }
}

TEST(GroundPrimitive, HeightsStayWithinTheFeatureHeight) {
  const double h = 0.04;
  for (PrimitiveKind kind : kGroundPrimitives) {
    const HeightGrid grid = generatePrimitiveTerrain(testGeometry(), specOf(kind, h, 1.1));
    for (double z : grid.values()) {
      ASSERT_TRUE(std::isfinite(z));
      if (kind == PrimitiveKind::kHole) {
        ASSERT_TRUE(z == 0.0 || z == -h) << z;
      } else {
        ASSERT_GE(z, 0.0) << toString(kind);
        ASSERT_LE(z, h + kTolerance) << toString(kind);
      }
    }
  }
}

TEST(GroundPrimitive, BaseHeightRaisesTheWholeGeneratedGrid) {
  PrimitiveSpec spec = specOf(PrimitiveKind::kHill, 0.02, 0.0);
  const HeightGrid plain = generatePrimitiveTerrain(testGeometry(), spec);
  spec.base_height = -0.3;
  const HeightGrid lowered = generatePrimitiveTerrain(testGeometry(), spec);
  for (std::size_t k = 0; k < plain.values().size(); ++k) {
    ASSERT_NEAR(lowered.values()[k], plain.values()[k] - 0.3, kTolerance);
  }
}

// A terrain with structure and a few unknown cells to stamp into.
HeightGrid wavyTerrain() {
  HeightGrid grid(testGeometry(), 0.0);
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j)
      grid(i, j) = 0.01 * std::sin(0.3 * i) * std::cos(0.2 * j);
  }
  grid(kCentre, kCentre - 30) = std::numeric_limits<double>::quiet_NaN();  // far outside
  grid(kCentre - 15, 20) = std::numeric_limits<double>::quiet_NaN();       // inside the footprint
  return grid;
}

TEST(StampPrimitive, AddModeChangesOnlyTheFootprint) {
  const HeightGrid before = wavyTerrain();
  HeightGrid after = before;
  PrimitiveSpec spec = specOf(PrimitiveKind::kStepEdge, 0.03, 0.5);
  spec.centre = {0.1, 0.2};
  stampPrimitive(after, spec);
  int inside = 0;
  for (int i = 0; i < after.rows(); ++i) {
    for (int j = 0; j < after.cols(); ++j) {
      const Eigen::Vector2d xy = cellCentre(after.geometry(), {i, j});
      const double old = before(i, j);
      if ((xy - spec.centre).norm() > spec.footprint_radius) {
        if (std::isnan(old)) {
          ASSERT_TRUE(std::isnan(after(i, j)));
        } else {
          ASSERT_EQ(after(i, j), old) << i << "," << j;
        }
      } else {
        ++inside;
        if (std::isnan(old)) {
          ASSERT_TRUE(std::isnan(after(i, j))) << "unknown stays unknown in add mode";
        } else {
          ASSERT_NEAR(after(i, j), old + primitiveProfile(spec, xy), kTolerance);
        }
      }
    }
  }
  // The disc of radius 6 cm holds about π·12² ≈ 452 cells of 5 mm.
  EXPECT_GT(inside, 420);
  EXPECT_LT(inside, 480);
}

TEST(StampPrimitive, ReplaceModeLevelsTheFootprintToTheBaseHeight) {
  const HeightGrid before = wavyTerrain();
  HeightGrid after = before;
  PrimitiveSpec spec = specOf(PrimitiveKind::kHole, 0.02, 0.0);
  spec.centre = {0.1, 0.2};
  spec.mode = StampMode::kReplace;
  spec.base_height = 0.005;
  stampPrimitive(after, spec);
  for (int i = 0; i < after.rows(); ++i) {
    for (int j = 0; j < after.cols(); ++j) {
      const Eigen::Vector2d xy = cellCentre(after.geometry(), {i, j});
      if ((xy - spec.centre).norm() <= spec.footprint_radius) {
        ASSERT_NEAR(after(i, j), 0.005 + primitiveProfile(spec, xy), kTolerance);
      } else if (!std::isnan(before(i, j))) {
        ASSERT_EQ(after(i, j), before(i, j));
      }
    }
  }
  EXPECT_NEAR(after(40, 20), 0.005 - 0.02, kTolerance);  // the pit at (0.1, 0.2)
}

TEST(StampPrimitive, FootprintMayOverhangOrMissTheGrid) {
  const HeightGrid before = wavyTerrain();
  HeightGrid after = before;
  PrimitiveSpec spec = specOf(PrimitiveKind::kHill, 0.04, 0.0);
  spec.centre = {-0.03, 0.25};  // 3 cm off the left edge: columns 0..6 within 6 cm
  stampPrimitive(after, spec);
  for (int i = 0; i < after.rows(); ++i) {
    for (int j = 7; j < after.cols(); ++j) {
      if (!std::isnan(before(i, j))) {
        ASSERT_EQ(after(i, j), before(i, j));
      }
    }
  }
  EXPECT_GT(after(kCentre, 0), before(kCentre, 0) + 0.005);  // the hill flank at r = 3 cm

  HeightGrid missed = before;
  spec.centre = {5.0, -5.0};
  stampPrimitive(missed, spec);
  for (std::size_t k = 0; k < before.values().size(); ++k) {
    const double b = before.values()[k];
    if (!std::isnan(b)) {
      ASSERT_EQ(missed.values()[k], b);
    }
  }
}

TEST(StampPrimitive, UnboundedFootprintOnFlatGroundEqualsTheGeneratedPrimitive) {
  for (PrimitiveKind kind : kGroundPrimitives) {
    PrimitiveSpec spec = specOf(kind, 0.03, 2.0);
    spec.footprint_radius = std::numeric_limits<double>::infinity();
    HeightGrid stamped(testGeometry(), 0.0);
    stampPrimitive(stamped, spec);
    const HeightGrid generated = generatePrimitiveTerrain(testGeometry(), spec);
    for (std::size_t k = 0; k < stamped.values().size(); ++k) {
      ASSERT_EQ(stamped.values()[k], generated.values()[k]) << toString(kind);
    }
  }
}

TEST(PrimitiveSpec, OutOfRangeValuesAreInputErrorsNamingTheField) {
  auto expectError = [](PrimitiveSpec spec, const std::string& field) {
    try {
      spec.validate();
      ADD_FAILURE() << "expected InputError for " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
    HeightGrid grid(testGeometry(), 0.0);
    EXPECT_THROW(stampPrimitive(grid, spec), InputError);
    EXPECT_THROW((void)generatePrimitiveTerrain(testGeometry(), spec), InputError);
  };
  const PrimitiveSpec good = specOf(PrimitiveKind::kHill, 0.02, 0.0);
  EXPECT_NO_THROW(good.validate());
  PrimitiveSpec s = good;
  s.height = -0.001;
  expectError(s, "height");
  s.height = 0.0401;
  expectError(s, "height");
  s.height = std::numeric_limits<double>::quiet_NaN();
  expectError(s, "height");
  s = good;
  s.size = 0.0;
  expectError(s, "size");
  s.size = -0.01;
  expectError(s, "size");
  s = good;
  s.yaw = std::numeric_limits<double>::infinity();
  expectError(s, "yaw");
  s = good;
  s.footprint_radius = 0.0;
  expectError(s, "footprint");
  s = good;
  s.centre.x() = std::numeric_limits<double>::quiet_NaN();
  expectError(s, "centre");
  s = good;
  s.height = 0.0;
  EXPECT_NO_THROW(s.validate()) << "height 0 is the paper's lowest primitive";
  s.height = kMaxPrimitiveHeight;
  EXPECT_NO_THROW(s.validate());
}

}  // namespace
}  // namespace foothold
