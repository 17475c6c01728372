#include "foothold/terrain/terrain_family.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 10;
constexpr double kStraightEndX = 0.90;  // start x 0.30 + 0.6 m
constexpr double kTol = 1e-9;

// Scenes are generated once per (family, seed) and shared by the tests.
const FamilyScene& sceneOf(TerrainFamily family, std::uint64_t seed) {
  static std::map<std::pair<TerrainFamily, std::uint64_t>, FamilyScene> cache;
  auto found = cache.find({family, seed});
  if (found == cache.end()) {
    found = cache.emplace(std::make_pair(family, seed), generateFamilyScene(family, seed)).first;
  }
  return found->second;
}

double parameter(const FamilyScene& scene, const std::string& name) {
  for (const FamilyParameter& p : scene.parameters) {
    if (p.name == name) return p.value;
  }
  ADD_FAILURE() << "no parameter " << name << " in " << toString(scene.family);
  return std::nan("");
}

double cellX(const HeightGrid& g, int col) {
  return g.geometry().origin.x() + col * g.resolution();
}

double minHeight(const HeightGrid& g) {
  return *std::min_element(g.values().begin(), g.values().end());
}

double maxHeight(const HeightGrid& g) {
  return *std::max_element(g.values().begin(), g.values().end());
}

// Distance from `xy` to the nearest edge of the span of cell centres [m].
double edgeMargin(const HeightGrid& g, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d low = g.geometry().origin;
  const Eigen::Vector2d high = low + g.resolution() * Eigen::Vector2d(g.cols() - 1, g.rows() - 1);
  return std::min({xy.x() - low.x(), high.x() - xy.x(), xy.y() - low.y(), high.y() - xy.y()});
}

// 4-connected components of the cells for which `member` holds.
template <typename Member>
std::vector<std::vector<std::pair<int, int>>> components(const HeightGrid& g, Member member) {
  std::vector<int> label(g.values().size(), -1);
  std::vector<std::vector<std::pair<int, int>>> result;
  for (int i0 = 0; i0 < g.rows(); ++i0) {
    for (int j0 = 0; j0 < g.cols(); ++j0) {
      const std::size_t k0 = static_cast<std::size_t>(i0) * g.cols() + j0;
      if (label[k0] >= 0 || !member(g(i0, j0))) continue;
      std::vector<std::pair<int, int>> cells{{i0, j0}};
      label[k0] = static_cast<int>(result.size());
      for (std::size_t n = 0; n < cells.size(); ++n) {
        const auto [i, j] = cells[n];
        const int di[] = {1, -1, 0, 0};
        const int dj[] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int a = i + di[d];
          const int b = j + dj[d];
          if (a < 0 || b < 0 || a >= g.rows() || b >= g.cols()) continue;
          const std::size_t k = static_cast<std::size_t>(a) * g.cols() + b;
          if (label[k] >= 0 || !member(g(a, b))) continue;
          label[k] = label[k0];
          cells.emplace_back(a, b);
        }
      }
      result.push_back(std::move(cells));
    }
  }
  return result;
}

bool touchesEdge(const HeightGrid& g, const std::vector<std::pair<int, int>>& cells) {
  return std::any_of(cells.begin(), cells.end(), [&](const auto& c) {
    return c.first == 0 || c.second == 0 || c.first == g.rows() - 1 || c.second == g.cols() - 1;
  });
}

// Runs of equal membership along row i (member or not, length in cells),
// the runs at either end of the row left out (cut by the grid's edge).
struct RowRun {
  bool member = false;
  int length = 0;
};
template <typename Member>
std::vector<RowRun> innerRuns(const HeightGrid& g, int row, Member member) {
  std::vector<RowRun> runs;
  int start = 0;
  for (int j = 1; j <= g.cols(); ++j) {
    if (j < g.cols() && member(g(row, j)) == member(g(row, start))) continue;
    if (start > 0 && j < g.cols()) runs.push_back({member(g(row, start)), j - start});
    start = j;
  }
  return runs;
}

// ---------------------------------------------------------------- names --

TEST(TerrainFamily, NamesRoundTripAndAreListed) {
  std::set<std::string> names;
  for (TerrainFamily family : kAllTerrainFamilies) {
    const std::string name(toString(family));
    EXPECT_EQ(parseTerrainFamily(name), family) << name;
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_NE(terrainFamilyNames().find(name), std::string::npos) << name;
  }
  EXPECT_EQ(names.size(), 10u);
  EXPECT_EQ(toString(TerrainFamily::kStonesDeep), "stones-deep");
  EXPECT_EQ(toString(TerrainFamily::kStonesShallow), "stones-shallow");
  EXPECT_EQ(terrainFamilyNames().substr(0, 13), "rough, rocky,");
}

TEST(TerrainFamily, UnknownNamesAreInputErrorsListingTheValidOnes) {
  for (const char* text : {"", "stones", "Stones-deep", "rocky ", "flat", "stones_deep"}) {
    try {
      (void)parseTerrainFamily(text);
      ADD_FAILURE() << "'" << text << "' parsed";
    } catch (const InputError& e) {
      const std::string message = e.what();
      std::string quoted = "'";
      quoted.append(text).append("'");
      EXPECT_NE(message.find(quoted), std::string::npos) << message;
      EXPECT_NE(message.find("stones-shallow, stones-deep"), std::string::npos) << message;
    }
  }
}

// ------------------------------------------------------- every family --

TEST(TerrainFamily, SameFamilyAndSeedGiveABitIdenticalScene) {
  for (TerrainFamily family : kAllTerrainFamilies) {
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const FamilyScene& first = sceneOf(family, seed);
      const FamilyScene again = generateFamilyScene(family, seed);
      SCOPED_TRACE(std::string(toString(family)) + " seed " + std::to_string(seed));
      EXPECT_EQ(again.family, family);
      EXPECT_EQ(again.seed, seed);
      ASSERT_TRUE(again.heights.geometry().sameAs(first.heights.geometry()));
      EXPECT_TRUE(std::equal(first.heights.values().begin(), first.heights.values().end(),
                             again.heights.values().begin()));
      EXPECT_EQ(again.start, first.start);
      EXPECT_EQ(again.path, first.path);
      ASSERT_EQ(again.parameters.size(), first.parameters.size());
      for (std::size_t k = 0; k < first.parameters.size(); ++k) {
        EXPECT_EQ(again.parameters[k].name, first.parameters[k].name);
        EXPECT_EQ(again.parameters[k].value, first.parameters[k].value);
      }
    }
  }
}

TEST(TerrainFamily, DifferentSeedsGiveDifferentTerrains) {
  for (TerrainFamily family : kAllTerrainFamilies) {
    for (std::uint64_t a = kFirstSeed; a <= kLastSeed; ++a) {
      for (std::uint64_t b = a + 1; b <= kLastSeed; ++b) {
        const HeightGrid& ga = sceneOf(family, a).heights;
        const HeightGrid& gb = sceneOf(family, b).heights;
        EXPECT_FALSE(std::equal(ga.values().begin(), ga.values().end(), gb.values().begin()))
            << toString(family) << " seeds " << a << " and " << b;
      }
    }
  }
}

TEST(TerrainFamily, TheSameSeedGivesDifferentTerrainsInDifferentFamilies) {
  for (std::size_t a = 0; a < kAllTerrainFamilies.size(); ++a) {
    for (std::size_t b = a + 1; b < kAllTerrainFamilies.size(); ++b) {
      const HeightGrid& ga = sceneOf(kAllTerrainFamilies[a], 1).heights;
      const HeightGrid& gb = sceneOf(kAllTerrainFamilies[b], 1).heights;
      if (!ga.geometry().sameAs(gb.geometry())) continue;  // rocky
      EXPECT_FALSE(std::equal(ga.values().begin(), ga.values().end(), gb.values().begin()))
          << toString(kAllTerrainFamilies[a]) << " vs " << toString(kAllTerrainFamilies[b]);
    }
  }
  // The two stone families share their generator and draw order: only the
  // per-family seeding tells them apart.
  EXPECT_NE(parameter(sceneOf(TerrainFamily::kStonesShallow, 1), "stone_side_min"),
            parameter(sceneOf(TerrainFamily::kStonesDeep, 1), "stone_side_min"));
}

TEST(TerrainFamily, ScenesHaveTheDocumentedLayoutAndFiniteHeights) {
  for (TerrainFamily family : kAllTerrainFamilies) {
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const FamilyScene& scene = sceneOf(family, seed);
      SCOPED_TRACE(std::string(toString(family)) + " seed " + std::to_string(seed));
      const GridGeometry& g = scene.heights.geometry();
      EXPECT_EQ(g.origin, Eigen::Vector2d::Zero());
      EXPECT_DOUBLE_EQ(g.resolution, 0.005);
      for (double z : scene.heights.values())
        ASSERT_TRUE(std::isfinite(z));
      if (family == TerrainFamily::kRocky) {
        EXPECT_EQ(g.cols, 301);
        EXPECT_EQ(g.rows, 301);
        EXPECT_EQ(scene.path, "forward 0.5; left 0.06; turn 45; forward 0.1");
      } else {
        EXPECT_EQ(g.cols, 281);  // 1.4 m
        EXPECT_EQ(g.rows, 201);  // 1.0 m
        EXPECT_EQ(scene.start, Eigen::Vector3d(0.30, 0.50, 0.0));
        EXPECT_EQ(scene.path, "forward 0.6");
      }
    }
  }
}

TEST(TerrainFamily, StartAndPathEndLieWellInsideTheGrid) {
  for (TerrainFamily family : kAllTerrainFamilies) {
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const FamilyScene& scene = sceneOf(family, seed);
      SCOPED_TRACE(std::string(toString(family)) + " seed " + std::to_string(seed));
      const Eigen::Vector2d start = scene.start.head<2>();
      Eigen::Vector2d end = start + Eigen::Vector2d(0.6, 0.0);
      // The rocky mock-up keeps the paper's start, 0.25 m in from the low-x
      // edge with its 0.25 m rock-free start area; the other scenes start
      // 0.30 m in.
      double start_margin = 0.30;
      if (family == TerrainFamily::kRocky) {
        const double turn = std::numbers::pi / 4;
        end = start + Eigen::Vector2d(0.5 + 0.1 * std::cos(turn), 0.06 + 0.1 * std::sin(turn));
        start_margin = 0.25;
        EXPECT_NEAR((end - start).norm(), 0.5855, 1e-4);
      }
      EXPECT_GE(edgeMargin(scene.heights, start), start_margin - kTol);
      EXPECT_GE(edgeMargin(scene.heights, end), 0.30 - kTol);
    }
  }
}

// Each family's parameters, in order, with the documented range of each.
struct Range {
  std::string name;
  double low;
  double high;
  bool integral = false;
};

std::vector<Range> documentedRanges(TerrainFamily family) {
  switch (family) {
    case TerrainFamily::kRough:
      return {{"amplitude", 0.02, 0.04}, {"feature_length", 0.06, 0.10}};
    case TerrainFamily::kRocky:
      return {{"rock_count", 184, 184, true}, {"tallest_rock_height", 0.10, 0.15}};
    case TerrainFamily::kStonesShallow:
    case TerrainFamily::kStonesDeep: {
      const bool deep = family == TerrainFamily::kStonesDeep;
      return {{"stone_side_min", 0.04, 0.08},
              {"stone_side_max", 0.04, 0.08},
              {"gap_min", 0.01, 0.03},
              {"gap_max", 0.01, 0.03},
              {"gap_depth", deep ? 0.05 : 0.03, deep ? 0.06 : 0.04},
              {"top_amplitude", 0.01, 0.02}};
    }
    case TerrainFamily::kRubble:
      return {{"diameter_max", 0.06, 0.09}, {"coverage", 0.6, 0.9}};
    case TerrainFamily::kBlocks:
      return {{"coverage", 0.3, 0.6}, {"rotated_fraction", 0.0, 1.0}};
    case TerrainFamily::kPits:
      return {{"pit_depth", 0.02, 0.05}, {"coverage", 0.1, 0.3}};
    case TerrainFamily::kSlope:
      return {{"slope_deg", 5.0, 15.0},
              {"downhill_direction_deg", 0.0, 315.0},
              {"bump_amplitude", 0.005, 0.015}};
    case TerrainFamily::kStairs:
      return {{"steps", 2, 4, true},
              {"rise", 0.015, 0.03},
              {"top_landing", 0.10, 0.20},
              {"tread", 0.08, 0.15}};
    case TerrainFamily::kMixed:
      break;
  }
  return {};
}

// Checks `parameters[first..]` against the ranges of `family`; returns the
// index after them.
std::size_t expectInRanges(TerrainFamily family, const std::vector<FamilyParameter>& parameters,
                           std::size_t first, const std::string& prefix) {
  const std::vector<Range> ranges = documentedRanges(family);
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const Range& r = ranges[k];
    if (first + k >= parameters.size()) {
      ADD_FAILURE() << "missing " << prefix << r.name;
      return parameters.size();
    }
    const FamilyParameter& p = parameters[first + k];
    EXPECT_EQ(p.name, prefix + r.name);
    EXPECT_GE(p.value, r.low) << p.name;
    EXPECT_LE(p.value, r.high) << p.name;
    if (r.integral) {
      EXPECT_EQ(p.value, std::round(p.value)) << p.name;
    }
    if (r.name == "downhill_direction_deg") {
      EXPECT_EQ(std::fmod(p.value, 45.0), 0.0) << "a multiple of 45 deg: " << p.value;
      if (!prefix.empty()) {
        EXPECT_TRUE(p.value == 0.0 || p.value == 180.0) << "a band slopes along x: " << p.value;
      }
    }
  }
  return first + ranges.size();
}

TEST(TerrainFamily, EveryDrawnParameterIsWithinItsDocumentedRange) {
  std::set<double> directions;
  for (TerrainFamily family : kAllTerrainFamilies) {
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const FamilyScene& scene = sceneOf(family, seed);
      SCOPED_TRACE(std::string(toString(family)) + " seed " + std::to_string(seed));
      const std::vector<FamilyParameter>& p = scene.parameters;
      if (family != TerrainFamily::kMixed) {
        EXPECT_EQ(expectInRanges(family, p, 0, ""), p.size()) << "no other parameters";
      } else {
        ASSERT_FALSE(p.empty());
        EXPECT_EQ(p[0].name, "band_count");
        const int bands = static_cast<int>(p[0].value);
        EXPECT_GE(bands, 3);
        EXPECT_LE(bands, 5);
        std::size_t next = 1;
        for (int band = 1; band <= bands && next + 3 <= p.size(); ++band) {
          const std::string prefix = "band" + std::to_string(band) + ".";
          EXPECT_EQ(p[next].name, prefix + "family");
          const auto index = static_cast<std::size_t>(p[next].value);
          ASSERT_LT(index, kAllTerrainFamilies.size());
          const TerrainFamily band_family = kAllTerrainFamilies[index];
          EXPECT_NE(band_family, TerrainFamily::kRocky);
          EXPECT_NE(band_family, TerrainFamily::kMixed);
          EXPECT_NE(band_family, TerrainFamily::kStairs);
          EXPECT_EQ(p[next + 1].name, prefix + "x_min");
          EXPECT_EQ(p[next + 2].name, prefix + "x_max");
          next = expectInRanges(band_family, p, next + 3, prefix);
        }
        EXPECT_EQ(next, p.size()) << "no other parameters";
      }
      if (family == TerrainFamily::kStonesShallow || family == TerrainFamily::kStonesDeep) {
        EXPECT_LE(parameter(scene, "stone_side_min"), parameter(scene, "stone_side_max"));
        EXPECT_LE(parameter(scene, "gap_min"), parameter(scene, "gap_max"));
      }
      if (family == TerrainFamily::kStairs) {
        // Both flights and the top landing fit before the far edge, 0.05 m to spare.
        const double flights = 2.0 * parameter(scene, "steps") * parameter(scene, "tread");
        EXPECT_LE(0.50 + flights + parameter(scene, "top_landing"), 1.35 + kTol);
      }
      if (family == TerrainFamily::kSlope)
        directions.insert(parameter(scene, "downhill_direction_deg"));
    }
  }
  EXPECT_GE(directions.size(), 3u) << "ten seeds draw several slope directions";
}

// ------------------------------------------------------ family shapes --

TEST(TerrainFamily, StoneGapsHaveTheirDepthAndWidthAndStoneTopsAreFlat) {
  for (TerrainFamily family : {TerrainFamily::kStonesShallow, TerrainFamily::kStonesDeep}) {
    const bool deep = family == TerrainFamily::kStonesDeep;
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const FamilyScene& scene = sceneOf(family, seed);
      SCOPED_TRACE(std::string(toString(family)) + " seed " + std::to_string(seed));
      const HeightGrid& g = scene.heights;
      const double r = g.resolution();
      const double floor = minHeight(g);
      const auto onStone = [floor](double z) { return z > floor; };

      // Stones never touch, so each component of stone cells is one stone.
      const auto stones = components(g, onStone);
      ASSERT_GT(stones.size(), 100u);
      double top_sum = 0.0;
      const double amplitude = parameter(scene, "top_amplitude");
      for (const auto& stone : stones) {
        const double top = g(stone.front().first, stone.front().second);
        for (const auto& [i, j] : stone)
          ASSERT_EQ(g(i, j), top) << "flat top";
        EXPECT_LE(std::abs(top), amplitude + kTol);
        top_sum += top;
      }
      const double depth = top_sum / static_cast<double>(stones.size()) - floor;
      EXPECT_NEAR(depth, parameter(scene, "gap_depth"), 1e-9);
      EXPECT_GE(depth, deep ? 0.05 : 0.03);
      EXPECT_LE(depth, deep ? 0.06 : 0.04);

      // Along rows: each inner run of stone cells is one stone's side and each
      // run of gap cells between stones is at least one gap wide.
      const double side_min = parameter(scene, "stone_side_min");
      const double side_max = parameter(scene, "stone_side_max");
      const double gap_min = parameter(scene, "gap_min");
      const double gap_max = parameter(scene, "gap_max");
      int gaps_in_range = 0;
      int gaps = 0;
      for (int i = 0; i < g.rows(); i += 7) {
        for (const RowRun& run : innerRuns(g, i, onStone)) {
          const double width = run.length * r;
          if (run.member) {
            EXPECT_GE(width, side_min - r - kTol);
            EXPECT_LE(width, side_max + r + kTol);
          } else {
            ++gaps;
            EXPECT_GE(width, gap_min - r - kTol);
            EXPECT_GE(width, 0.01 - r - kTol);
            if (width <= gap_max + r + kTol && width <= 0.03 + r + kTol) ++gaps_in_range;
          }
        }
      }
      EXPECT_GT(gaps_in_range, gaps / 2) << "most gaps along x are 1–3 cm (the others run "
                                            "along a y-gap)";
    }
  }
}

TEST(TerrainFamily, PitsAreFootSizedAndAtTheirDepthInFlatGround) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const FamilyScene& scene = sceneOf(TerrainFamily::kPits, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const HeightGrid& g = scene.heights;
    const double depth = parameter(scene, "pit_depth");
    std::size_t pit_cells = 0;
    for (double z : g.values()) {
      ASSERT_TRUE(z == 0.0 || z == -depth) << z;
      pit_cells += z < 0.0 ? 1 : 0;
    }
    EXPECT_EQ(minHeight(g), -depth);
    EXPECT_EQ(maxHeight(g), 0.0);
    const double coverage = static_cast<double>(pit_cells) / g.values().size();
    EXPECT_GE(coverage, parameter(scene, "coverage"));
    EXPECT_LE(coverage, parameter(scene, "coverage") + 0.002) << "stops at the drawn coverage";

    const auto pits = components(g, [](double z) { return z < 0.0; });
    ASSERT_GT(pits.size(), 50u);
    for (const auto& pit : pits) {
      if (touchesEdge(g, pit)) continue;
      int low = g.cols();
      int high = -1;
      for (const auto& cell : pit) {
        low = std::min(low, cell.second);
        high = std::max(high, cell.second);
      }
      const double across = (high - low + 1) * g.resolution();
      EXPECT_GE(across, 0.02 - g.resolution() - kTol);
      EXPECT_LE(across, 0.04 + g.resolution() + kTol) << "a separate pit, not a trench";
    }
  }
}

TEST(TerrainFamily, BlocksAreFlatToppedAndOneToFourCentimetresHigh) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const FamilyScene& scene = sceneOf(TerrainFamily::kBlocks, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const HeightGrid& g = scene.heights;
    std::size_t block_cells = 0;
    for (double z : g.values()) {
      ASSERT_TRUE(z == 0.0 || (z >= 0.01 && z <= 0.04)) << z;
      block_cells += z > 0.0 ? 1 : 0;
    }
    const double coverage = static_cast<double>(block_cells) / g.values().size();
    EXPECT_GE(coverage, parameter(scene, "coverage"));
    EXPECT_LE(coverage, parameter(scene, "coverage") + 0.02) << "stops at the drawn coverage";
    // On a flat top neighbouring cells have exactly the same height; only
    // the edges of overlapping blocks differ.
    std::size_t pairs = 0;
    std::size_t equal = 0;
    for (int i = 0; i < g.rows(); ++i) {
      for (int j = 0; j + 1 < g.cols(); ++j) {
        if (g(i, j) == 0.0 || g(i, j + 1) == 0.0) continue;
        ++pairs;
        equal += g(i, j) == g(i, j + 1) ? 1 : 0;
      }
    }
    ASSERT_GT(pairs, 1000u);
    EXPECT_GT(static_cast<double>(equal) / pairs, 0.9);
  }
}

TEST(TerrainFamily, SlopeFitsAPlaneOfTheDrawnInclinationAndDirection) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const FamilyScene& scene = sceneOf(TerrainFamily::kSlope, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const HeightGrid& g = scene.heights;
    // Least squares z = c0 + c1 x + c2 y over every cell.
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int i = 0; i < g.rows(); ++i) {
      for (int j = 0; j < g.cols(); ++j) {
        const Eigen::Vector3d row(1.0, cellX(g, j), i * g.resolution());
        normal += row * row.transpose();
        rhs += row * g(i, j);
      }
    }
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);
    const double inclination_deg = std::atan(c.tail<2>().norm()) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(inclination_deg, parameter(scene, "slope_deg"), 0.3);
    EXPECT_GE(inclination_deg, 5.0 - 0.3);
    EXPECT_LE(inclination_deg, 15.0 + 0.3);
    double downhill_deg = std::atan2(-c.z(), -c.y()) * 180.0 / std::numbers::pi;
    if (downhill_deg < -1.0) downhill_deg += 360.0;
    EXPECT_NEAR(downhill_deg, parameter(scene, "downhill_direction_deg"), 2.0);
    // The plane passes through the start; the bumps are centred on it.
    const auto start = cellContaining(g.geometry(), scene.start.head<2>());
    ASSERT_TRUE(start.has_value());
    EXPECT_LE(std::abs(g(*start)), 0.5 * parameter(scene, "bump_amplitude") + kTol);
  }
}

TEST(TerrainFamily, StairsGoUpAndDownFromAFlatStartLanding) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const FamilyScene& scene = sceneOf(TerrainFamily::kStairs, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const HeightGrid& g = scene.heights;
    const int steps = static_cast<int>(parameter(scene, "steps"));
    const double rise = parameter(scene, "rise");
    EXPECT_EQ(maxHeight(g), rise * steps);
    EXPECT_EQ(minHeight(g), 0.0);
    const int mid = g.rows() / 2;
    for (int j = 0; j < g.cols(); ++j) {
      // The flight runs along x: every row is the same profile.
      for (int i = 0; i < g.rows(); ++i)
        ASSERT_EQ(g(i, j), g(mid, j));
      // The start landing: at least 0.35 m, centred on the start, is level ground.
      if (cellX(g, j) <= scene.start.x() + 0.175 + kTol) {
        ASSERT_EQ(g(mid, j), 0.0) << j;
      }
    }
    // Up by one rise per step to the top, then down the same, ending level.
    std::vector<double> levels{0.0};
    for (int j = 1; j < g.cols(); ++j) {
      if (g(mid, j) != g(mid, j - 1)) levels.push_back(g(mid, j));
    }
    ASSERT_EQ(levels.size(), static_cast<std::size_t>(2 * steps + 1));
    for (int k = 0; k <= steps; ++k) {
      EXPECT_NEAR(levels[k], k * rise, 1e-12);
      EXPECT_NEAR(levels[2 * steps - k], k * rise, 1e-12);
    }
    EXPECT_EQ(g(mid, g.cols() - 1), 0.0) << "the down flight ends inside the grid";
  }
}

TEST(TerrainFamily, MixedScenesCrossBandsOfAtLeastThreeFamilies) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const FamilyScene& scene = sceneOf(TerrainFamily::kMixed, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int bands = static_cast<int>(parameter(scene, "band_count"));
    std::set<double> families;
    double previous_end = 0.0;
    for (int band = 1; band <= bands; ++band) {
      const std::string prefix = "band" + std::to_string(band) + ".";
      families.insert(parameter(scene, prefix + "family"));
      const double x_min = parameter(scene, prefix + "x_min");
      const double x_max = parameter(scene, prefix + "x_max");
      EXPECT_EQ(x_min, previous_end) << "bands are contiguous";
      EXPECT_GT(x_max, x_min);
      if (band < bands) {
        // Every boundary lies on the walk, beyond the start.
        EXPECT_GT(x_max, scene.start.x());
        EXPECT_LT(x_max, kStraightEndX);
      }
      previous_end = x_max;
    }
    EXPECT_NEAR(previous_end, 1.4, 1e-12);
    EXPECT_GE(families.size(), 3u);
    EXPECT_EQ(families.size(), static_cast<std::size_t>(bands)) << "one family per band";
  }
}

}  // namespace
}  // namespace foothold
