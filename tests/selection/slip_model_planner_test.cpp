#include "foothold/selection/slip_model_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

using testing::kResolution;
using testing::stepMap;

constexpr int kEdgeCol = 30;
const Eigen::Vector2d kOnTheEdge(kEdgeCol* kResolution, 30 * kResolution);

// A linear model of `data` with no penalty and no clamp (exact on exact data).
std::shared_ptr<const SlipModel> exactLinearModel(const SlipDataset& data) {
  SlipModelOptions options;
  options.basis = SlipBasisKind::kPolynomial;
  options.degree = 1;
  options.ridge_lambda = 0.0;
  options.clamp = false;
  return std::make_shared<const SlipModel>(SlipModel::fit(data, options));
}

// slip = 0.05 + 4·drop_r30mm + 2·k2_5x5, fitted exactly by a linear model
// (no penalty, no clamp) from a grid of input values.
std::shared_ptr<const SlipModel> dropPenaltyModel() {
  SlipDataset data;
  data.input_names = {"drop_r30mm", "k2_5x5"};
  for (int a = 0; a <= 10; ++a) {
    for (int b = 0; b <= 10; ++b) {
      const double drop = 0.005 * a;
      const double k2 = 0.002 * b;
      data.inputs.push_back(drop);
      data.inputs.push_back(k2);
      data.slip.push_back(0.05 + 4.0 * drop + 2.0 * k2);
      data.source_rows.push_back(data.slip.size() - 1);
    }
  }
  return exactLinearModel(data);
}

// The model's Q over the window by brute force, one cell at a time, equals
// the selector's, and the choice is its least Q (ties: nearer, then first).
TEST(SlipModelPlanner, ChoosesTheLeastQOfThePerCellDescriptors) {
  HeightGrid map = stepMap(kEdgeCol, 0.03);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c)
      map(r, c) += 1e-4 * r;  // a slight tilt: no two cells alike
  }
  const auto model = dropPenaltyModel();
  SlipModelPlanner selector(model);
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  double best = std::numeric_limits<double>::infinity();
  int best_index = -1;
  for (int i = 0; i < static_cast<int>(ws.q.size()); ++i) {
    const CellIndex cell = ws.features.mapCell(i / 15, i % 15);
    if (!map.geometry().contains(cell)) {
      EXPECT_EQ(ws.exclusion[static_cast<std::size_t>(i)], ExclusionReason::kUnknown);
      continue;
    }
    const DescriptorVector d = computeDescriptors(map, nullptr, cell);
    const std::array<double, 2> x{d[static_cast<std::size_t>(Descriptor::kDrop30mm)],
                                  d[static_cast<std::size_t>(Descriptor::kK2Mean5x5)]};
    const double q = model->predict(x) + 8.0 * coefficientK4(map.geometry(), cell, kOnTheEdge);
    if (std::isnan(q)) continue;
    EXPECT_NEAR(ws.q[static_cast<std::size_t>(i)], q, 1e-12) << i;
    if (q < best) {
      best = q;
      best_index = i;
    }
  }
  EXPECT_EQ(choice.window_index, best_index);
  // The model's penalty keeps the foot out of the 3 cm zone above the cliff
  // (only the tilt's millimetre is left of the drop).
  const DescriptorVector chosen = computeDescriptors(map, nullptr, choice.cell);
  EXPECT_LT(chosen[static_cast<std::size_t>(Descriptor::kDrop30mm)], 0.001);
}

// With the shipped model, Q of every window cell is bit for bit the model's
// prediction from that cell's own descriptors (computeDescriptors) and K3,
// plus k·K4: the block and batched paths change no result.
TEST(SlipModelPlanner, ShippedModelQIsBitIdenticalToThePerCellPrediction) {
  const auto model = std::make_shared<const SlipModel>(
      loadSlipModel(std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "models" / "learned.json"));
  HeightGrid map = stepMap(kEdgeCol, 0.03);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.004, 0.004);
  for (double& z : map.values())
    z += noise(rng);
  map(28, 27) = std::numeric_limits<double>::quiet_NaN();
  SlipModelPlanner selector(model);
  SelectionWorkspace ws;
  const LearnedPlannerParams params;
  for (const Eigen::Vector2d& nominal :
       {kOnTheEdge, Eigen::Vector2d(2 * kResolution, 3 * kResolution)}) {
    (void)selector.choose({.map = map, .nominal_xy = nominal}, ws);
    const auto& names = descriptorNames();
    for (int i = 0; i < static_cast<int>(ws.q.size()); ++i) {
      const CellIndex cell = ws.features.mapCell(i / 15, i % 15);
      const DescriptorVector v = computeDescriptors(map, nullptr, cell);
      std::vector<double> x;
      for (const std::string& name : model->inputNames()) {
        if (name == "K3") {
          x.push_back(ws.features.k3[static_cast<std::size_t>(i)]);
          continue;
        }
        const auto at = std::find(names.begin(), names.end(), name);
        ASSERT_NE(at, names.end()) << name;
        x.push_back(v[static_cast<std::size_t>(at - names.begin())]);
      }
      const double q = model->predict(x) + params.k * ws.features.k4[static_cast<std::size_t>(i)];
      const double got = ws.q[static_cast<std::size_t>(i)];
      if (std::isnan(q) || std::isnan(ws.features.z[static_cast<std::size_t>(i)])) {
        EXPECT_TRUE(std::isnan(got)) << i;
        continue;
      }
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(q))
          << "cell " << i << ": " << got << " vs " << q;
    }
  }
}

TEST(SlipModelPlanner, UnknownCellsAreExcluded) {
  HeightGrid map = stepMap(kEdgeCol, 0.0);
  map(30, 30) = std::numeric_limits<double>::quiet_NaN();
  SlipModelPlanner selector(dropPenaltyModel());
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  EXPECT_NE(choice.cell, (CellIndex{30, 30}));
  EXPECT_EQ(ws.exclusion[7 * 15 + 7], ExclusionReason::kUnknown);
}

TEST(SlipModelPlanner, RefusesAnInputItCannotCompute) {
  SlipDataset data;
  data.input_names = {"wetness"};
  for (int i = 0; i < 10; ++i) {
    data.inputs.push_back(i);
    data.slip.push_back(0.1 * i);
    data.source_rows.push_back(static_cast<std::size_t>(i));
  }
  SlipModelOptions options;
  options.basis = SlipBasisKind::kPolynomial;
  options.degree = 1;
  const auto model = std::make_shared<const SlipModel>(SlipModel::fit(data, options));
  try {
    SlipModelPlanner selector{model};
    ADD_FAILURE() << "a model input named 'wetness' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "model input 'wetness' is neither a terrain descriptor nor K1..K4"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SlipModelPlanner{nullptr}, InputError);
}

// slip = 0.1 + 2·height_above_nominal, fitted exactly.
std::shared_ptr<const SlipModel> heightPenaltyModel() {
  SlipDataset data;
  data.input_names = {std::string(kHeightAboveNominal)};
  for (int a = -10; a <= 10; ++a) {
    data.inputs.push_back(0.005 * a);
    data.slip.push_back(0.1 + 2.0 * 0.005 * a);
    data.source_rows.push_back(data.slip.size() - 1);
  }
  return exactLinearModel(data);
}

// The height above the nominal foothold is each cell's height minus the
// centre cell's; with the centre unknown, minus the mean of the known cells
// of the 3 × 3 around it.
TEST(SlipModelPlanner, HeightAboveNominalIsMeasuredFromTheCentreCell) {
  HeightGrid map = stepMap(kEdgeCol, 0.03);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c)
      map(r, c) += 1e-3 * r;
  }
  SlipModelPlanner selector(heightPenaltyModel());
  SelectionWorkspace ws;
  const LearnedPlannerParams params;
  const auto check = [&](double base) {
    for (int i = 0; i < static_cast<int>(ws.q.size()); ++i) {
      const double z = ws.features.z[static_cast<std::size_t>(i)];
      if (std::isnan(z)) continue;
      const double q =
          0.1 + 2.0 * (z - base) + params.k * ws.features.k4[static_cast<std::size_t>(i)];
      EXPECT_NEAR(ws.q[static_cast<std::size_t>(i)], q, 1e-12) << i;
    }
  };
  FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  const CellIndex centre = ws.features.mapCell(7, 7);
  check(map(centre));
  // The model prefers lower cells: the choice is below the step.
  EXPECT_LT(choice.cell.col, kEdgeCol);

  double sum = 0.0;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (dr != 0 || dc != 0) sum += map(centre.row + dr, centre.col + dc);
    }
  }
  map(centre) = std::numeric_limits<double>::quiet_NaN();
  choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  check(sum / 8.0);
}

TEST(SlipModelPlanner, InputNamesAreTheDescriptorsAndTheCoefficients) {
  for (std::string_view name : descriptorNames())
    EXPECT_NO_THROW(requireSlipModelInput(name)) << name;
  for (std::string_view name : {"K1", "K2", "K3", "K4"})
    EXPECT_NO_THROW(requireSlipModelInput(name)) << name;
  EXPECT_NO_THROW(requireSlipModelInput(kHeightAboveNominal));
  for (std::string_view name : {"", "K5", "k1", "slope ", "wetness"})
    EXPECT_THROW(requireSlipModelInput(name), InputError) << name;
}

}  // namespace
}  // namespace foothold
