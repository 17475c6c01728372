#include "foothold/learning/tree_ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {

void TreeEnsembleOptions::validate() const {
  const auto fail = [](const std::string& what) { throw InputError("boosted trees: " + what); };
  if (trees < 1 || trees > kMaxTreeCount) {
    fail("trees " + std::to_string(trees) + " is out of range (1.." +
         std::to_string(kMaxTreeCount) + ")");
  }
  if (max_depth < 1 || max_depth > kMaxTreeDepth) {
    fail("max_depth " + std::to_string(max_depth) + " is out of range (1.." +
         std::to_string(kMaxTreeDepth) + ")");
  }
  const auto fraction = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0 && v <= 1.0)) {
      fail(std::string(name) + " " + formatNumber(v) + " must be in (0, 1]");
    }
  };
  fraction(learning_rate, "learning_rate");
  fraction(subsample, "subsample");
  fraction(column_sample, "column_sample");
  if (!(std::isfinite(min_child_weight) && min_child_weight >= 0.0)) {
    fail("min_child_weight " + formatNumber(min_child_weight) + " must be a finite number >= 0");
  }
  if (!(std::isfinite(l2_penalty) && l2_penalty >= 0.0)) {
    fail("l2_penalty " + formatNumber(l2_penalty) + " must be a finite number >= 0");
  }
}

TreeEnsemble TreeEnsemble::fromTrees(std::size_t dims, float base_score,
                                     std::vector<RegressionTree> trees) {
  if (dims == 0) throw InputError("boosted trees: no inputs");
  if (trees.empty()) throw InputError("boosted trees: no tree");
  if (trees.size() > static_cast<std::size_t>(kMaxTreeCount)) {
    throw InputError("boosted trees: " + std::to_string(trees.size()) + " trees (at most " +
                     std::to_string(kMaxTreeCount) + ")");
  }
  if (!std::isfinite(base_score)) throw InputError("boosted trees: base_score is not finite");
  TreeEnsemble out;
  out.dims_ = dims;
  out.base_score_ = base_score;
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const RegressionTree& tree = trees[t];
    const std::size_t n = tree.nodeCount();
    const auto fail = [t](std::size_t node, const std::string& what) {
      throw InputError("boosted trees: tree " + std::to_string(t) + ", node " +
                       std::to_string(node) + ": " + what);
    };
    if (n == 0) throw InputError("boosted trees: tree " + std::to_string(t) + " has no node");
    if (tree.value.size() != n || tree.left.size() != n || tree.right.size() != n) {
      throw InputError("boosted trees: tree " + std::to_string(t) +
                       ": feature, value, left and right must have the same size");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(tree.value[i])) fail(i, "value is not finite");
      if (tree.feature[i] < 0) {
        if (tree.feature[i] != -1 || tree.left[i] != -1 || tree.right[i] != -1) {
          fail(i, "a leaf must have feature, left and right -1");
        }
        ++out.leaves_;
        continue;
      }
      if (static_cast<std::size_t>(tree.feature[i]) >= dims) {
        fail(i, "feature " + std::to_string(tree.feature[i]) + " is not an input (0.." +
                    std::to_string(dims - 1) + ")");
      }
      for (const std::int32_t child : {tree.left[i], tree.right[i]}) {
        // Children after their parent: every path from the root ends.
        if (child <= static_cast<std::int32_t>(i) || static_cast<std::size_t>(child) >= n) {
          fail(i, "child " + std::to_string(child) + " must be a later node of the tree (" +
                      std::to_string(i + 1) + ".." + std::to_string(n - 1) + ")");
        }
      }
    }
  }
  out.trees_ = std::move(trees);
  for (const RegressionTree& tree : out.trees_) {
    const auto base = static_cast<std::int32_t>(out.flat_feature_.size());
    out.root_.push_back(base);
    const std::size_t n = tree.nodeCount();
    // Depth of every node; children come after their parents.
    std::vector<std::int32_t> depth(n, 0);
    std::int32_t deepest = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto self = base + static_cast<std::int32_t>(i);
      if (tree.feature[i] < 0) {
        out.flat_feature_.push_back(0);
        out.flat_left_.push_back(self);
        out.flat_right_.push_back(self);
        deepest = std::max(deepest, depth[i]);
      } else {
        out.flat_feature_.push_back(tree.feature[i]);
        out.flat_left_.push_back(base + tree.left[i]);
        out.flat_right_.push_back(base + tree.right[i]);
        // A node may have more than one parent: its depth is the longest
        // path to it, so that depth_ steps reach a leaf along every path.
        for (const std::int32_t child : {tree.left[i], tree.right[i]}) {
          std::int32_t& d = depth[static_cast<std::size_t>(child)];
          d = std::max(d, depth[i] + 1);
        }
      }
      out.flat_value_.push_back(tree.value[i]);
    }
    out.depth_.push_back(deepest);
  }
  return out;
}

double TreeEnsemble::predict(const double* x) const noexcept {
  // The walk of predictColumns for one point, in single precision as
  // XGBoost predicts: the same inputs give the same bits.
  float sum = base_score_;
  for (std::size_t t = 0; t < root_.size(); ++t) {
    std::int32_t node = root_[t];
    for (std::int32_t d = 0; d < depth_[t]; ++d) {
      const auto v = static_cast<float>(x[flat_feature_[static_cast<std::size_t>(node)]]);
      const auto i = static_cast<std::size_t>(node);
      node = v < flat_value_[i] ? flat_left_[i] : flat_right_[i];
    }
    sum += flat_value_[static_cast<std::size_t>(node)];
  }
  return sum;
}

void TreeEnsemble::predictColumns(const float* const* columns, std::size_t count,
                                  float* sums) const noexcept {
  for (std::size_t c = 0; c < count; ++c)
    sums[c] = base_score_;
  const std::int32_t* feature = flat_feature_.data();
  const float* value = flat_value_.data();
  const std::int32_t* left = flat_left_.data();
  const std::int32_t* right = flat_right_.data();
  for (std::size_t t = 0; t < root_.size(); ++t) {
    const std::int32_t root = root_[t];
    const std::int32_t depth = depth_[t];
    for (std::size_t c = 0; c < count; ++c) {
      std::int32_t node = root;
      for (std::int32_t d = 0; d < depth; ++d) {
        const float v = columns[feature[node]][c];
        node = v < value[node] ? left[node] : right[node];
      }
      sums[c] += value[node];
    }
  }
}

}  // namespace foothold
