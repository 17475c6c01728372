// The slip model file (format in docs/learning.md, "Slip models").
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/learning/slip_model.hpp"

namespace foothold {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kValidationMethod = "grouped_k_fold";
constexpr std::uint64_t kMaxCount = std::numeric_limits<std::size_t>::max();

// One value of a parsed document and the dotted key that leads to it. Every
// accessor checks the type and range and throws an InputError naming the
// source and the key.
class Node {
 public:
  Node(const Json& value, std::string key, const std::string& source)
      : value_(&value), key_(std::move(key)), source_(&source) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(*source_ + ": key '" + key_ + "' " + problem);
  }

  [[nodiscard]] bool isNull() const noexcept { return value_->is_null(); }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

  /// The member `name` of this object.
  [[nodiscard]] Node operator[](const std::string& name) const {
    const std::string path = key_.empty() ? name : key_ + "." + name;
    if (!value_->is_object()) fail("must be an object");
    const auto it = value_->find(name);
    if (it == value_->end()) throw InputError(*source_ + ": missing key '" + path + "'");
    return Node(*it, path, *source_);
  }

  /// Element i of this array (i < arraySize()).
  [[nodiscard]] Node at(std::size_t i) const {
    return Node((*value_)[i], key_ + "[" + std::to_string(i) + "]", *source_);
  }
  /// The size of this array; `expected` when given must match.
  [[nodiscard]] std::size_t arraySize(std::optional<std::size_t> expected = std::nullopt) const {
    if (!value_->is_array()) fail("must be an array");
    if (expected && value_->size() != *expected) {
      fail("must have " + std::to_string(*expected) + " entries, not " +
           std::to_string(value_->size()));
    }
    return value_->size();
  }

  [[nodiscard]] double number() const {
    if (!value_->is_number()) fail("must be a number");
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  /// A number, or NaN for null.
  [[nodiscard]] double numberOrNull() const {
    return isNull() ? std::numeric_limits<double>::quiet_NaN() : number();
  }
  [[nodiscard]] std::vector<double> numbers(std::optional<std::size_t> expected) const {
    const std::size_t size = arraySize(expected);
    std::vector<double> out(size);
    for (std::size_t i = 0; i < size; ++i)
      out[i] = at(i).number();
    return out;
  }
  /// An integer in lo..hi.
  [[nodiscard]] std::uint64_t count(std::uint64_t lo, std::uint64_t hi) const {
    if (!value_->is_number_unsigned()) fail("must be an integer >= 0");
    const auto v = value_->get<std::uint64_t>();
    if (v < lo || v > hi) {
      fail("is " + std::to_string(v) + ", outside " + std::to_string(lo) + ".." +
           std::to_string(hi));
    }
    return v;
  }
  /// An integer in lo..hi (which may be negative).
  [[nodiscard]] std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    if (!value_->is_number_integer()) fail("must be an integer");
    if (value_->is_number_unsigned() &&
        value_->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
      fail("is " + std::to_string(value_->get<std::uint64_t>()) + ", outside " +
           std::to_string(lo) + ".." + std::to_string(hi));
    }
    const auto v = value_->get<std::int64_t>();
    if (v < lo || v > hi) {
      fail("is " + std::to_string(v) + ", outside " + std::to_string(lo) + ".." +
           std::to_string(hi));
    }
    return v;
  }
  [[nodiscard]] bool flag() const {
    if (!value_->is_boolean()) fail("must be true or false");
    return value_->get<bool>();
  }
  [[nodiscard]] std::string text() const {
    if (!value_->is_string()) fail("must be a string");
    return value_->get<std::string>();
  }

 private:
  const Json* value_;
  std::string key_;
  const std::string* source_;
};

Json parseDocument(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    // parse_error for bad syntax, out_of_range for numbers beyond a double (1e309), …
    throw InputError(source + ": not valid JSON: " + e.what());
  }
}

Json optionalNumber(double v) {
  return std::isnan(v) ? Json(nullptr) : Json(v);
}

std::string descriptionOf(SlipBasisKind kind) {
  if (kind == SlipBasisKind::kBoostedTrees) {
    return "Predicted slip = basis.base_score + sum over basis.forest of the value of the leaf "
           "reached, in single precision: at a node with feature f >= 0 go to left if "
           "float(x_f) < value, else to right; a leaf has feature -1. The inputs are not "
           "standardised. A prediction is clamped to prediction_clamp unless it is null.";
  }
  const std::string common =
      "Predicted slip = sum_t coefficients[t] * b_t(z), z_i = (x_i - mean_i) / scale_i for the "
      "inputs in order (standardisation). ";
  if (kind == SlipBasisKind::kPolynomial) {
    return common +
           "b = every monomial of total degree <= basis.degree in z, graded lexicographic: 1, "
           "z_a, z_a*z_b (a <= b), z_a*z_b*z_c (a <= b <= c). A prediction is clamped to "
           "prediction_clamp unless it is null.";
  }
  return common +
         "b = 1, then per input i: z_i and max(0, z_i - basis.knot_values[i][j]) for each knot, "
         "then z_a*z_b for a < b when basis.interactions. A prediction is clamped to "
         "prediction_clamp unless it is null.";
}

Json validationToJson(const std::optional<SlipModelValidation>& record) {
  if (!record) return nullptr;
  const SlipModelValidation& v = *record;
  Json out = Json::object();
  out["method"] = kValidationMethod;
  out["folds"] = v.folds;
  out["group_by"] = v.group_by.empty() ? Json(nullptr) : Json(v.group_by);
  out["seed"] = v.seed;
  out["n"] = v.quality.n;
  out["rmse"] = v.quality.rmse;
  out["r2"] = optionalNumber(v.quality.r2);
  out["spearman"] = optionalNumber(v.quality.spearman);
  out["candidates"] = v.candidates;
  return out;
}

std::optional<SlipModelValidation> validationFromJson(const Node& node, const std::string& source) {
  if (node.isNull()) return std::nullopt;
  if (node["method"].text() != kValidationMethod) {
    node["method"].fail("must be \"" + std::string(kValidationMethod) + "\"");
  }
  SlipModelValidation v;
  v.folds = static_cast<int>(node["folds"].count(2, std::numeric_limits<int>::max()));
  const Node group = node["group_by"];
  if (!group.isNull()) {
    v.group_by = group.text();
    if (v.group_by.empty()) group.fail("must be a column name or null");
  }
  v.seed = node["seed"].count(0, std::numeric_limits<std::uint64_t>::max());
  v.quality.n = static_cast<std::size_t>(node["n"].count(1, kMaxCount));
  v.quality.rmse = node["rmse"].number();
  v.quality.r2 = node["r2"].numberOrNull();
  v.quality.spearman = node["spearman"].numberOrNull();
  v.candidates = static_cast<std::size_t>(node["candidates"].count(1, kMaxCount));
  try {
    v.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": key '" + node.key() + "': " + e.what());
  }
  return v;
}

// The trees of a "boosted_trees" basis, and their options into `t`.
std::shared_ptr<const TreeEnsemble> treesFromJson(const Node& basis, std::size_t d,
                                                  const std::string& source,
                                                  TreeEnsembleOptions& t) {
  t.trees = static_cast<int>(basis["trees"].count(1, kMaxTreeCount));
  t.max_depth = static_cast<int>(basis["max_depth"].count(1, kMaxTreeDepth));
  t.learning_rate = basis["learning_rate"].number();
  t.min_child_weight = basis["min_child_weight"].number();
  t.subsample = basis["subsample"].number();
  t.column_sample = basis["column_sample"].number();
  t.l2_penalty = basis["l2_penalty"].number();
  t.seed = basis["seed"].count(0, std::numeric_limits<std::uint64_t>::max());
  try {
    t.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": key 'basis': " + e.what());
  }
  const auto single = [](const Node& node) {
    const double v = node.number();
    if (std::abs(v) > std::numeric_limits<float>::max()) node.fail("is beyond a float");
    return static_cast<float>(v);
  };
  const float base = single(basis["base_score"]);
  const Node forest = basis["forest"];
  const std::size_t count = forest.arraySize(static_cast<std::size_t>(t.trees));
  std::vector<RegressionTree> trees(count);
  constexpr std::int64_t kMaxNode = std::numeric_limits<std::int32_t>::max();
  for (std::size_t k = 0; k < count; ++k) {
    const Node tree = forest.at(k);
    const std::size_t n = tree["feature"].arraySize();
    RegressionTree& out = trees[k];
    for (std::size_t i = 0; i < n; ++i) {
      out.feature.push_back(static_cast<std::int32_t>(tree["feature"].at(i).integer(-1, kMaxNode)));
    }
    static_cast<void>(tree["value"].arraySize(n));
    for (std::size_t i = 0; i < n; ++i)
      out.value.push_back(single(tree["value"].at(i)));
    for (const char* side : {"left", "right"}) {
      const Node children = tree[side];
      static_cast<void>(children.arraySize(n));
      std::vector<std::int32_t>& to = side[0] == 'l' ? out.left : out.right;
      for (std::size_t i = 0; i < n; ++i)
        to.push_back(static_cast<std::int32_t>(children.at(i).integer(-1, kMaxNode)));
    }
  }
  try {
    return std::make_shared<const TreeEnsemble>(TreeEnsemble::fromTrees(d, base, std::move(trees)));
  } catch (const InputError& e) {
    throw InputError(source + ": key 'basis.forest': " + e.what());
  }
}

Json selectionToJson(const std::optional<SlipModelSelection>& record) {
  if (!record) return nullptr;
  return {{"method", "walked"},       {"k", record->k},         {"candidates", record->candidates},
          {"scores", record->scores}, {"walks", record->walks}, {"seed", record->seed}};
}

// The optional "selection" record (absent in files without one).
std::optional<SlipModelSelection> selectionFromJson(const Json& doc, const Node& root,
                                                    const std::string& source) {
  if (!doc.contains("selection") || doc["selection"].is_null()) return std::nullopt;
  const Node node = root["selection"];
  if (node["method"].text() != "walked") node["method"].fail("must be \"walked\"");
  SlipModelSelection s;
  s.k = node["k"].number();
  s.candidates = node["candidates"].numbers(std::nullopt);
  s.scores = node["scores"].numbers(s.candidates.size());
  s.walks = static_cast<std::size_t>(node["walks"].count(1, kMaxCount));
  s.seed = node["seed"].count(0, std::numeric_limits<std::uint64_t>::max());
  try {
    s.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": key 'selection': " + e.what());
  }
  return s;
}

}  // namespace

std::string SlipModel::toJson() const {
  if (names_.empty()) {
    throw InputError("slip model: an empty model (neither fitted nor loaded) has no file");
  }
  Json doc = Json::object();
  doc["kind"] = kSlipModelKind;
  doc["format_version"] = trees_ ? 2 : 1;
  doc["description"] = descriptionOf(options_.basis);
  doc["inputs"] = names_;
  Json basis = Json::object();
  if (trees_) {
    const TreeEnsembleOptions& t = options_.trees;
    basis["kind"] = "boosted_trees";
    basis["trees"] = t.trees;
    basis["max_depth"] = t.max_depth;
    basis["learning_rate"] = t.learning_rate;
    basis["min_child_weight"] = t.min_child_weight;
    basis["subsample"] = t.subsample;
    basis["column_sample"] = t.column_sample;
    basis["l2_penalty"] = t.l2_penalty;
    basis["seed"] = t.seed;
    basis["base_score"] = static_cast<double>(trees_->baseScore());
    Json forest = Json::array();
    for (const RegressionTree& tree : trees_->trees()) {
      // A float widened to double prints in a form that reads back to the same float.
      forest.push_back({{"feature", tree.feature},
                        {"value", std::vector<double>(tree.value.begin(), tree.value.end())},
                        {"left", tree.left},
                        {"right", tree.right}});
    }
    basis["forest"] = std::move(forest);
  } else if (options_.basis == SlipBasisKind::kPolynomial) {
    basis["kind"] = "polynomial";
    basis["degree"] = options_.degree;
  } else {
    basis["kind"] = "hinge";
    basis["knots"] = options_.knots;
    basis["interactions"] = options_.interactions;
    Json knots = Json::array();
    for (std::size_t i = 0; i < names_.size(); ++i) {
      const std::span<const double> k = this->knots(i);
      knots.push_back(std::vector<double>(k.begin(), k.end()));
    }
    basis["knot_values"] = knots;
  }
  doc["basis"] = basis;
  doc["standardisation"] = {{"mean", mean_}, {"scale", scale_}};
  doc["ridge_lambda"] = options_.ridge_lambda;
  doc["coefficients"] = coefficients_;
  doc["prediction_clamp"] =
      options_.clamp ? Json({{"min", slip_min_}, {"max", slip_max_}}) : Json(nullptr);
  doc["training"] = {{"command", provenance_.command}, {"data_digest", provenance_.data_digest},
                     {"samples", provenance_.samples}, {"groups", provenance_.groups},
                     {"slip_min", slip_min_},          {"slip_max", slip_max_}};
  doc["validation"] = validationToJson(validation_);
  if (selection_) doc["selection"] = selectionToJson(selection_);
  // Text that is not UTF-8 (a command line with such a path) is written with U+FFFD.
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

SlipModel SlipModel::fromJson(std::string_view text, const std::string& source) {
  const Json doc = parseDocument(text, source);
  if (!doc.is_object()) throw InputError(source + ": not a slip model (not a JSON object)");
  const Node root(doc, "", source);

  // Another kind of model file says so before its version can mislead.
  const auto kind = doc.find("kind");
  if (kind != doc.end() && kind->is_string() && kind->get<std::string>() != kSlipModelKind) {
    throw InputError(source + ": not a slip model: key 'kind' is \"" + kind->get<std::string>() +
                     "\", not \"" + std::string(kSlipModelKind) + "\"");
  }
  // Then the version: a newer file may have any layout.
  const Node version = root["format_version"];
  const std::uint64_t v = version.count(0, std::numeric_limits<std::uint64_t>::max());
  if (v > static_cast<std::uint64_t>(kSlipModelFormatVersion)) {
    throw InputError(source + ": format_version " + std::to_string(v) +
                     " was written by a newer foothold; this build reads slip model versions up "
                     "to " +
                     std::to_string(kSlipModelFormatVersion));
  }
  const auto format_version = version.count(1, kSlipModelFormatVersion);
  if (root["kind"].text() != kSlipModelKind) {
    root["kind"].fail("must be \"" + std::string(kSlipModelKind) + "\"");
  }

  SlipModel model;
  const Node inputs = root["inputs"];
  const std::size_t d = inputs.arraySize();
  if (d == 0 || d > kMaxSlipModelInputs) {
    inputs.fail("must list 1.." + std::to_string(kMaxSlipModelInputs) + " input names");
  }
  for (std::size_t i = 0; i < d; ++i) {
    std::string name = inputs.at(i).text();
    if (name.empty()) inputs.at(i).fail("must not be empty");
    for (const std::string& earlier : model.names_) {
      if (earlier == name) inputs.at(i).fail("repeats input '" + name + "'");
    }
    model.names_.push_back(std::move(name));
  }

  const Node basis = root["basis"];
  const std::string basis_kind = basis["kind"].text();
  model.knot_offsets_.assign(1, 0);
  if (basis_kind == "polynomial") {
    model.options_.basis = SlipBasisKind::kPolynomial;
    model.options_.degree = static_cast<int>(basis["degree"].count(1, kMaxSlipModelDegree));
  } else if (basis_kind == "hinge") {
    model.options_.basis = SlipBasisKind::kHinge;
    model.options_.knots = static_cast<int>(basis["knots"].count(1, kMaxSlipModelKnots));
    model.options_.interactions = basis["interactions"].flag();
    const Node all = basis["knot_values"];
    static_cast<void>(all.arraySize(d));
    for (std::size_t i = 0; i < d; ++i) {
      const Node list = all.at(i);
      if (list.arraySize() > static_cast<std::size_t>(model.options_.knots)) {
        list.fail("has more than " + std::to_string(model.options_.knots) + " knots");
      }
      const std::vector<double> k = list.numbers(std::nullopt);
      for (std::size_t j = 1; j < k.size(); ++j) {
        if (!(k[j] > k[j - 1])) list.fail("must be strictly increasing");
      }
      model.knot_values_.insert(model.knot_values_.end(), k.begin(), k.end());
      model.knot_offsets_.push_back(model.knot_values_.size());
    }
  } else if (basis_kind == "boosted_trees") {
    if (format_version < 2) basis["kind"].fail("\"boosted_trees\" needs format_version 2");
    model.options_.basis = SlipBasisKind::kBoostedTrees;
    model.trees_ = treesFromJson(basis, d, source, model.options_.trees);
  } else {
    basis["kind"].fail("must be \"hinge\", \"polynomial\" or \"boosted_trees\"");
  }

  const Node standardisation = root["standardisation"];
  model.mean_ = standardisation["mean"].numbers(d);
  model.scale_ = standardisation["scale"].numbers(d);
  for (std::size_t i = 0; i < d; ++i) {
    if (!(model.scale_[i] > 0.0)) standardisation["scale"].at(i).fail("must be > 0");
  }
  const Node lambda = root["ridge_lambda"];
  model.options_.ridge_lambda = lambda.number();
  if (model.options_.ridge_lambda < 0.0) lambda.fail("must be >= 0");
  model.coefficients_ = root["coefficients"].numbers(model.trees_ ? 0 : model.expectedBasisSize());
  model.tabulatePieces();

  const Node training = root["training"];
  model.provenance_.command = training["command"].text();
  model.provenance_.data_digest = training["data_digest"].text();
  model.provenance_.samples = static_cast<std::size_t>(training["samples"].count(0, kMaxCount));
  model.provenance_.groups = static_cast<std::size_t>(training["groups"].count(0, kMaxCount));
  model.slip_min_ = training["slip_min"].number();
  model.slip_max_ = training["slip_max"].number();
  if (model.slip_min_ > model.slip_max_) training["slip_max"].fail("must be >= slip_min");

  const Node clamp = root["prediction_clamp"];
  model.options_.clamp = !clamp.isNull();
  if (model.options_.clamp &&
      (clamp["min"].number() != model.slip_min_ || clamp["max"].number() != model.slip_max_)) {
    clamp.fail(
        "must be null or the training slip range {\"min\": training.slip_min, \"max\": "
        "training.slip_max}");
  }
  model.validation_ = validationFromJson(root["validation"], source);
  model.selection_ = selectionFromJson(doc, root, source);
  return model;
}

SlipModel loadSlipModel(const std::filesystem::path& path) {
  return SlipModel::fromJson(readTextFile(path, "slip model"), path.string());
}

std::string modelFileKind(const std::filesystem::path& path) {
  const std::string source = path.string();
  const Json doc = parseDocument(readTextFile(path, "model file"), source);
  const auto kind = doc.is_object() ? doc.find("kind") : doc.end();
  if (!doc.is_object() || kind == doc.end() || !kind->is_string()) {
    throw InputError(source + ": not a foothold model file (no string key 'kind')");
  }
  return kind->get<std::string>();
}

}  // namespace foothold
