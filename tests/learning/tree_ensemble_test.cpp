// TreeEnsemble: growth by XGBoost, prediction as XGBoost predicts, and the
// checks on trees built from arrays.
#include "foothold/learning/tree_ensemble.hpp"

#include <gtest/gtest.h>
#include <xgboost/c_api.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;

struct Rows {
  std::vector<double> x;  // row-major, dims per row
  std::vector<double> y;
};

// n rows of `dims` inputs uniform in [0, 1], target = truth(row) + N(0, noise²).
template <typename Truth>
Rows makeRows(std::size_t n, std::size_t dims, Truth truth, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  Rows rows;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < dims; ++i)
      rows.x.push_back(unit(rng));
    rows.y.push_back(truth(&rows.x[r * dims]) + noise * gaussian(rng));
  }
  return rows;
}

TreeEnsembleOptions exactOptions(int trees, int depth) {
  TreeEnsembleOptions o;
  o.trees = trees;
  o.max_depth = depth;
  o.learning_rate = 0.3;
  o.subsample = 1.0;
  o.column_sample = 1.0;
  o.min_child_weight = 1.0;
  o.l2_penalty = 0.0;
  return o;
}

TEST(TreeEnsemble, AStepInOneInputIsLearnedAndSplitThere) {
  // y = 0.1 below x0 = 0.5, 0.4 above; x1 is noise the trees must ignore.
  const auto step = [](const double* x) { return x[0] < 0.5 ? 0.1 : 0.4; };
  const Rows rows = makeRows(2000, 2, step, 0.0, 3);
  const TreeEnsemble trees = TreeEnsemble::grow(rows.x, 2, rows.y, exactOptions(60, 1));
  ASSERT_EQ(trees.trees().size(), 60U);
  EXPECT_EQ(trees.leafCount(), 120U);  // depth 1: two leaves each
  const RegressionTree& first = trees.trees().front();
  ASSERT_EQ(first.nodeCount(), 3U);
  EXPECT_EQ(first.feature[0], 0);
  EXPECT_NEAR(first.value[0], 0.5, 2e-3);  // between the nearest rows on either side
  for (const double x0 : {0.05, 0.3, 0.49}) {
    const double x[2] = {x0, 0.7};
    // Within the rounding of the histogram bins the split is chosen from.
    EXPECT_NEAR(trees.predict(x), 0.1, 2e-3) << x0;
  }
  for (const double x0 : {0.51, 0.8, 0.99}) {
    const double x[2] = {x0, 0.2};
    EXPECT_NEAR(trees.predict(x), 0.4, 2e-3) << x0;
  }
}

TEST(TreeEnsemble, DepthTwoTreesModelAnInteraction) {
  // y = 1 only where both inputs exceed 0.5: no sum of one-input functions
  // fits it, two levels of splits do.
  const auto both = [](const double* x) { return x[0] > 0.5 && x[1] > 0.5 ? 1.0 : 0.0; };
  const Rows rows = makeRows(4000, 2, both, 0.0, 5);
  const TreeEnsemble deep = TreeEnsemble::grow(rows.x, 2, rows.y, exactOptions(80, 2));
  const TreeEnsemble stumps = TreeEnsemble::grow(rows.x, 2, rows.y, exactOptions(80, 1));
  const double corners[4][2] = {{0.2, 0.2}, {0.2, 0.8}, {0.8, 0.2}, {0.8, 0.8}};
  double stump_error = 0.0;
  for (const auto& x : corners) {
    EXPECT_NEAR(deep.predict(x), both(x), 5e-3);
    stump_error = std::max(stump_error, std::abs(stumps.predict(x) - both(x)));
  }
  // The additive fit of the four corners is off by a quarter at each.
  EXPECT_GT(stump_error, 0.2);
}

// The same trees as grow() makes, grown through the C API here, predict the
// same bits through XGBoost as through TreeEnsemble::predict.
TEST(TreeEnsemble, PredictsBitForBitAsXGBoost) {
  const auto smooth = [](const double* x) {
    return 0.2 + 0.3 * std::sin(6.0 * x[0]) * x[1] + 0.1 * x[2] * x[2];
  };
  const Rows rows = makeRows(3000, 3, smooth, 0.02, 9);
  TreeEnsembleOptions o;
  o.trees = 50;
  o.max_depth = 4;
  const TreeEnsemble trees = TreeEnsemble::grow(rows.x, 3, rows.y, o);

  std::vector<float> x(rows.x.begin(), rows.x.end());
  std::vector<float> y(rows.y.begin(), rows.y.end());
  double mean = 0.0;
  for (double v : rows.y)
    mean += v;
  mean /= static_cast<double>(rows.y.size());
  DMatrixHandle matrix = nullptr;
  ASSERT_EQ(XGDMatrixCreateFromMat(x.data(), rows.y.size(), 3, std::nanf(""), &matrix), 0);
  ASSERT_EQ(XGDMatrixSetFloatInfo(matrix, "label", y.data(), y.size()), 0);
  BoosterHandle booster = nullptr;
  ASSERT_EQ(XGBoosterCreate(&matrix, 1, &booster), 0);
  const std::vector<std::pair<std::string, std::string>> parameters = {
      {"objective", "reg:squarederror"},
      {"tree_method", "hist"},
      {"nthread", "1"},
      {"verbosity", "0"},
      {"seed", "1"},
      {"base_score", formatNumber(mean)},
      {"eta", "0.05"},
      {"max_depth", "4"},
      {"min_child_weight", "10"},
      {"subsample", "0.8"},
      {"colsample_bytree", "0.8"},
      {"lambda", "1"}};
  for (const auto& [name, value] : parameters)
    ASSERT_EQ(XGBoosterSetParam(booster, name.c_str(), value.c_str()), 0);
  for (int round = 0; round < o.trees; ++round)
    ASSERT_EQ(XGBoosterUpdateOneIter(booster, round, matrix), 0);

  // Fresh rows, as floats for XGBoost and as doubles for predict().
  const Rows fresh = makeRows(500, 3, smooth, 0.0, 10);
  std::vector<float> fx(fresh.x.begin(), fresh.x.end());
  DMatrixHandle test = nullptr;
  ASSERT_EQ(XGDMatrixCreateFromMat(fx.data(), fresh.y.size(), 3, std::nanf(""), &test), 0);
  const bst_ulong* shape = nullptr;
  bst_ulong dim = 0;
  const float* out = nullptr;
  ASSERT_EQ(
      XGBoosterPredictFromDMatrix(
          booster, test,
          R"({"type": 0, "training": false, "iteration_begin": 0, "iteration_end": 0, "strict_shape": false})",
          &shape, &dim, &out),
      0);
  for (std::size_t r = 0; r < fresh.y.size(); ++r) {
    const auto ours = static_cast<float>(trees.predict(&fresh.x[r * 3]));
    ASSERT_EQ(std::bit_cast<std::uint32_t>(ours), std::bit_cast<std::uint32_t>(out[r])) << r;
  }
  XGDMatrixFree(test);
  XGBoosterFree(booster);
  XGDMatrixFree(matrix);
}

TEST(TreeEnsemble, GrowingTwiceGivesTheSameTrees) {
  const auto f = [](const double* x) { return x[0] * x[1]; };
  const Rows rows = makeRows(1000, 2, f, 0.05, 4);
  TreeEnsembleOptions o;
  o.trees = 30;
  const TreeEnsemble a = TreeEnsemble::grow(rows.x, 2, rows.y, o);
  const TreeEnsemble b = TreeEnsemble::grow(rows.x, 2, rows.y, o);
  ASSERT_EQ(a.trees().size(), b.trees().size());
  for (std::size_t t = 0; t < a.trees().size(); ++t) {
    EXPECT_EQ(a.trees()[t].feature, b.trees()[t].feature);
    EXPECT_EQ(a.trees()[t].value, b.trees()[t].value);
  }
  o.seed = 2;  // another sample of rows and inputs per tree
  const TreeEnsemble c = TreeEnsemble::grow(rows.x, 2, rows.y, o);
  bool differs = false;
  for (std::size_t t = 0; t < a.trees().size(); ++t)
    differs = differs || a.trees()[t].value != c.trees()[t].value;
  EXPECT_TRUE(differs);
}

RegressionTree stump(std::int32_t feature, float threshold, float low, float high) {
  return RegressionTree{{feature, -1, -1}, {threshold, low, high}, {1, -1, -1}, {2, -1, -1}};
}

TEST(TreeEnsemble, FromTreesPredictsTheSumOfTheLeaves) {
  const TreeEnsemble e =
      TreeEnsemble::fromTrees(2, 0.5F, {stump(0, 1.0F, -0.1F, 0.2F), stump(1, 0.0F, 0.3F, 0.7F)});
  const double below[2] = {0.5, -1.0};
  const double above[2] = {1.0, 0.0};  // a value equal to the threshold goes right
  EXPECT_EQ(e.predict(below), 0.5F + -0.1F + 0.3F);
  EXPECT_EQ(e.predict(above), 0.5F + 0.2F + 0.7F);
  EXPECT_EQ(e.leafCount(), 4U);
}

// A file may share a node between two parents; predictColumns walks every
// path to its leaf as predict() does.
TEST(TreeEnsemble, PredictColumnsFollowsASharedNodeAsPredictDoes) {
  // Node 5 is a child of nodes 1 and 3 (depth 1) and of node 2 (depth 2), a
  // lower index than node 3: its depth is 3, and the path 0-1-2-5-6 takes
  // four steps.
  const RegressionTree shared{{0, 1, 0, 1, -1, 0, -1, -1},
                              {0.5F, 0.5F, 0.25F, 0.5F, 9.0F, 0.75F, -1.0F, 2.0F},
                              {1, 2, 4, 5, -1, 6, -1, -1},
                              {3, 5, 5, 7, -1, 7, -1, -1}};
  const TreeEnsemble e = TreeEnsemble::fromTrees(2, 0.0F, {shared});
  std::vector<float> a, b;
  std::vector<double> rows;
  for (const float x0 : {0.1F, 0.3F, 0.6F, 0.9F}) {
    for (const float x1 : {0.2F, 0.7F}) {
      a.push_back(x0);
      b.push_back(x1);
      rows.insert(rows.end(), {x0, x1});
    }
  }
  const float* columns[2] = {a.data(), b.data()};
  std::vector<float> sums(a.size());
  e.predictColumns(columns, a.size(), sums.data());
  for (std::size_t c = 0; c < a.size(); ++c)
    EXPECT_EQ(sums[c], static_cast<float>(e.predict(&rows[2 * c]))) << c;
  const double longest[2] = {0.3, 0.2};  // 0, 1, 2, 5, 6
  EXPECT_EQ(e.predict(longest), -1.0);
  EXPECT_EQ(sums[2], -1.0F);
}

TEST(TreeEnsemble, MalformedTreesAreRefusedByName) {
  const auto refused = [](std::vector<RegressionTree> trees, const std::string& expected) {
    const std::string message =
        errorOf([&] { (void)TreeEnsemble::fromTrees(2, 0.0F, std::move(trees)); });
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  };
  refused({}, "no tree");
  refused({RegressionTree{}}, "tree 0 has no node");
  RegressionTree loop = stump(0, 0.5F, 0.0F, 1.0F);
  loop.left[0] = 0;  // a node that is its own child would never end
  refused({stump(0, 0.5F, 0.0F, 1.0F), loop}, "tree 1, node 0: child 0 must be a later node");
  RegressionTree beyond = stump(0, 0.5F, 0.0F, 1.0F);
  beyond.right[0] = 3;
  refused({beyond}, "child 3 must be a later node");
  refused({stump(2, 0.5F, 0.0F, 1.0F)}, "feature 2 is not an input (0..1)");
  RegressionTree leaf_with_child = stump(0, 0.5F, 0.0F, 1.0F);
  leaf_with_child.left[1] = 2;
  refused({leaf_with_child}, "node 1: a leaf must have feature, left and right -1");
  refused({stump(0, 0.5F, std::numeric_limits<float>::infinity(), 1.0F)}, "value is not finite");
  RegressionTree short_values = stump(0, 0.5F, 0.0F, 1.0F);
  short_values.value.pop_back();
  refused({short_values}, "must have the same size");
  EXPECT_NE(errorOf([] {
              (void)TreeEnsemble::fromTrees(1, std::nanf(""), {stump(0, 0.5F, 0.0F, 1.0F)});
            }).find("base_score"),
            std::string::npos);
}

TEST(TreeEnsemble, BadOptionsAndDataAreClearErrors) {
  const Rows rows = makeRows(
      50, 1, [](const double* x) { return x[0]; }, 0.0, 1);
  const auto error = [&](const TreeEnsembleOptions& o) {
    return errorOf([&] { (void)TreeEnsemble::grow(rows.x, 1, rows.y, o); });
  };
  TreeEnsembleOptions o;
  o.trees = 0;
  EXPECT_NE(error(o).find("trees 0 is out of range"), std::string::npos);
  o = {};
  o.max_depth = 11;
  EXPECT_NE(error(o).find("max_depth 11"), std::string::npos);
  o = {};
  o.learning_rate = 0.0;
  EXPECT_NE(error(o).find("learning_rate 0 must be in (0, 1]"), std::string::npos);
  o = {};
  o.subsample = 1.5;
  EXPECT_NE(error(o).find("subsample"), std::string::npos);
  o = {};
  o.l2_penalty = -1.0;
  EXPECT_NE(error(o).find("l2_penalty"), std::string::npos);
  std::vector<double> nan_input = rows.x;
  nan_input[3] = std::nan("");
  EXPECT_NE(errorOf([&] { (void)TreeEnsemble::grow(nan_input, 1, rows.y, {}); }).find("not finite"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)TreeEnsemble::grow(rows.x, 2, rows.y, {}); }).find("input values"),
            std::string::npos);
}

}  // namespace
}  // namespace foothold
