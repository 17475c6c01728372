// TreeEnsemble::grow: the trees are grown by XGBoost's C API and read back
// from its JSON model into plain arrays (tree_ensemble.hpp). A build without
// XGBoost (the core alone) refuses to grow them.
#include "foothold/learning/tree_ensemble.hpp"

#if FOOTHOLD_WITH_XGBOOST
#include <xgboost/c_api.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

void check(int status, const char* what) {
  if (status != 0) {
    throw InputError(std::string("boosted trees: XGBoost ") + what +
                     " failed: " + XGBGetLastError());
  }
}

struct MatrixFree {
  void operator()(void* handle) const noexcept { XGDMatrixFree(handle); }
};
struct BoosterFree {
  void operator()(void* handle) const noexcept { XGBoosterFree(handle); }
};

// Parameters in the text XGBoost reads (shortest round-trip numbers).
std::string text(double v) {
  return formatNumber(v);
}

RegressionTree treeFromJson(const nlohmann::json& tree) {
  RegressionTree out;
  const auto& left = tree.at("left_children");
  const auto& right = tree.at("right_children");
  const auto& index = tree.at("split_indices");
  const auto& condition = tree.at("split_conditions");
  const std::size_t n = left.size();
  if (right.size() != n || index.size() != n || condition.size() != n) {
    throw InputError("boosted trees: XGBoost wrote a tree whose arrays differ in size");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int l = left[i].get<int>();
    const bool leaf = l == -1;
    out.feature.push_back(leaf ? -1 : index[i].get<std::int32_t>());
    out.value.push_back(condition[i].get<float>());
    out.left.push_back(l);
    out.right.push_back(right[i].get<std::int32_t>());
  }
  return out;
}

}  // namespace

TreeEnsemble TreeEnsemble::grow(std::span<const double> inputs, std::size_t dims,
                                std::span<const double> targets,
                                const TreeEnsembleOptions& options) {
  options.validate();
  const std::size_t rows = targets.size();
  if (dims == 0 || rows == 0 || inputs.size() != rows * dims) {
    throw InputError("boosted trees: " + std::to_string(inputs.size()) + " input values for " +
                     std::to_string(rows) + " rows of " + std::to_string(dims) + " inputs");
  }
  std::vector<float> x(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!std::isfinite(inputs[i])) throw InputError("boosted trees: an input is not finite");
    x[i] = static_cast<float>(inputs[i]);
  }
  std::vector<float> y(rows);
  double mean = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    if (!std::isfinite(targets[r])) throw InputError("boosted trees: a target is not finite");
    y[r] = static_cast<float>(targets[r]);
    mean += targets[r];
  }
  mean /= static_cast<double>(rows);

  DMatrixHandle matrix_handle = nullptr;
  check(XGDMatrixCreateFromMat(x.data(), rows, dims, std::nanf(""), &matrix_handle),
        "XGDMatrixCreateFromMat");
  const std::unique_ptr<void, MatrixFree> matrix(matrix_handle);
  check(XGDMatrixSetFloatInfo(matrix.get(), "label", y.data(), rows), "XGDMatrixSetFloatInfo");
  BoosterHandle booster_handle = nullptr;
  DMatrixHandle train[] = {matrix.get()};
  check(XGBoosterCreate(train, 1, &booster_handle), "XGBoosterCreate");
  const std::unique_ptr<void, BoosterFree> booster(booster_handle);
  // One thread and a fixed seed: the trees depend on the data and options only.
  const std::vector<std::pair<const char*, std::string>> parameters = {
      {"objective", "reg:squarederror"},
      {"tree_method", "hist"},
      {"nthread", "1"},
      {"verbosity", "0"},
      {"seed", std::to_string(options.seed)},
      {"base_score", text(mean)},
      {"eta", text(options.learning_rate)},
      {"max_depth", std::to_string(options.max_depth)},
      {"min_child_weight", text(options.min_child_weight)},
      {"subsample", text(options.subsample)},
      {"colsample_bytree", text(options.column_sample)},
      {"lambda", text(options.l2_penalty)},
  };
  for (const auto& [name, value] : parameters)
    check(XGBoosterSetParam(booster.get(), name, value.c_str()), "XGBoosterSetParam");
  for (int round = 0; round < options.trees; ++round)
    check(XGBoosterUpdateOneIter(booster.get(), round, matrix.get()), "XGBoosterUpdateOneIter");

  bst_ulong length = 0;
  const char* buffer = nullptr;
  check(XGBoosterSaveModelToBuffer(booster.get(), R"({"format": "json"})", &length, &buffer),
        "XGBoosterSaveModelToBuffer");
  try {
    const nlohmann::json model = nlohmann::json::parse(buffer, buffer + length);
    const auto& learner = model.at("learner");
    const float base =
        std::stof(learner.at("learner_model_param").at("base_score").get<std::string>());
    std::vector<RegressionTree> trees;
    for (const auto& tree : learner.at("gradient_booster").at("model").at("trees"))
      trees.push_back(treeFromJson(tree));
    return fromTrees(dims, base, std::move(trees));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("boosted trees: XGBoost's model could not be read: ") + e.what());
  } catch (const std::logic_error& e) {  // std::stof
    throw InputError(std::string("boosted trees: XGBoost's base_score could not be read: ") +
                     e.what());
  }
}

}  // namespace foothold

#else

#include "foothold/core/error.hpp"

namespace foothold {

TreeEnsemble TreeEnsemble::grow(std::span<const double>, std::size_t, std::span<const double>,
                                const TreeEnsembleOptions& options) {
  options.validate();
  throw InputError(
      "boosted trees: this foothold was built without XGBoost (the core alone), so it cannot "
      "grow trees; it can load and use a model of trees grown by a full build");
}

}  // namespace foothold

#endif
