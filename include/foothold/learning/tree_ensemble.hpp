// Gradient-boosted regression trees: a slip predictor that splits the inputs
// instead of expanding them in a basis.
//
// A ridge regression over hinges (slip_model.hpp) adds up one function per
// input; the interactions that matter on rough ground — a drop that is only
// harmful on a slope, an edge that only matters close by — need products of
// inputs it has only in pairs. A sum of shallow trees models them directly.
// The trees are grown by XGBoost (Chen & Guestrin 2016; Debian's
// libxgboost, docs/dependencies.md) and kept here as plain arrays, so that a
// robot evaluates a model with this file's few lines of code and no
// library: prediction = base_score + Σ_trees value(leaf reached), each split
// sending an input left when float(x) < threshold, in single precision as
// XGBoost predicts (bit for bit the same, tested).
//
// A TreeEnsemble is immutable once grown or built from its arrays and safe to
// share between threads; prediction allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace foothold {

/// Largest depth of a tree and number of trees of an ensemble.
inline constexpr int kMaxTreeDepth = 10;
inline constexpr int kMaxTreeCount = 5000;

/// One tree in arrays indexed by node, node 0 the root. An internal node has
/// feature ≥ 0 and children left, right > its own index (so every path ends);
/// a leaf has feature = left = right = −1 and its value in `value` (an
/// internal node's `value` is its split threshold).
struct RegressionTree {
  std::vector<std::int32_t> feature;
  std::vector<float> value;
  std::vector<std::int32_t> left;
  std::vector<std::int32_t> right;

  [[nodiscard]] std::size_t nodeCount() const noexcept { return feature.size(); }
};

/// How the trees are grown (XGBoost's parameters of the same names).
struct TreeEnsembleOptions {
  int trees = 200;               ///< boosting rounds, 1..kMaxTreeCount
  int max_depth = 4;             ///< 1..kMaxTreeDepth
  double learning_rate = 0.05;   ///< shrinkage of every tree, (0, 1]
  double min_child_weight = 10;  ///< least number of rows in a leaf (squared error), ≥ 0
  double subsample = 0.8;        ///< fraction of the rows each tree sees, (0, 1]
  double column_sample = 0.8;    ///< fraction of the inputs each tree sees, (0, 1]
  double l2_penalty = 1.0;       ///< XGBoost's lambda on the leaf values, ≥ 0
  std::uint64_t seed = 1;        ///< of the row and column sampling

  /// InputError naming the first value out of range.
  void validate() const;
};

/// A sum of regression trees over `dims` inputs.
class TreeEnsemble {
 public:
  TreeEnsemble() = default;

  /// From its arrays; InputError naming the tree and node of the first defect
  /// (sizes that differ, a feature outside 0..dims−1, a child index not after
  /// its parent or beyond the tree, a leaf with children, a value or base
  /// score that is not finite, no tree, more than kMaxTreeCount).
  [[nodiscard]] static TreeEnsemble fromTrees(std::size_t dims, float base_score,
                                              std::vector<RegressionTree> trees);

  /// Grows the trees with XGBoost on `rows` × `dims` row-major inputs (all
  /// finite) and their targets, on one thread, so the result depends only on
  /// the data and the options. InputError for invalid options or data, when
  /// XGBoost reports an error, and in a build without XGBoost (the core
  /// alone, -DFOOTHOLD_CORE_ONLY=ON).
  [[nodiscard]] static TreeEnsemble grow(std::span<const double> inputs, std::size_t dims,
                                         std::span<const double> targets,
                                         const TreeEnsembleOptions& options);

  /// The sum at x (dims() values, finite). Allocates nothing.
  [[nodiscard]] double predict(const double* x) const noexcept;
  /// The sums at `count` points given as dims() columns of floats
  /// (columns[i][c] = input i of point c), written to `sums`: bit for bit
  /// predict() of each point (the same float additions in the same order).
  /// Tree by tree over all points, each tree walked to its depth without
  /// a branch on the data, so it stays in cache and the walk pipelines.
  /// Allocates nothing.
  void predictColumns(const float* const* columns, std::size_t count, float* sums) const noexcept;

  [[nodiscard]] std::size_t dims() const noexcept { return dims_; }
  [[nodiscard]] float baseScore() const noexcept { return base_score_; }
  [[nodiscard]] const std::vector<RegressionTree>& trees() const noexcept { return trees_; }
  /// Number of leaves of all trees (the fitted values).
  [[nodiscard]] std::size_t leafCount() const noexcept { return leaves_; }

 private:
  std::size_t dims_ = 0;
  float base_score_ = 0.0F;
  std::vector<RegressionTree> trees_;
  std::size_t leaves_ = 0;
  // The layout predict and predictColumns walk (trees_ is what the file
  // holds): every tree's nodes concatenated, a leaf pointing
  // to itself (feature 0), so that `depth_[t]` steps from the root reach the
  // leaf of any point.
  std::vector<std::int32_t> flat_feature_;
  std::vector<float> flat_value_;
  std::vector<std::int32_t> flat_left_;
  std::vector<std::int32_t> flat_right_;
  std::vector<std::int32_t> root_;
  std::vector<std::int32_t> depth_;
};

}  // namespace foothold
