// JSON persistence of DecisionSurface (format described in docs/learning.md).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"
#include "foothold/learning/decision_surface.hpp"

namespace foothold {
namespace {

using nlohmann::json;

constexpr std::string_view kKind = "foothold.decision_surface";

// Reads keys of one JSON document and turns every defect into an InputError
// that names the file and the key path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(source_ + ": key '" + key + "' " + problem);
  }

  const json& member(const json& object, const std::string& parent, const std::string& key) const {
    const std::string path = parent.empty() ? key : parent + "." + key;
    if (!object.is_object()) fail(parent, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) throw InputError(source_ + ": missing key '" + path + "'");
    return *it;
  }

  long long integer(const json& value, const std::string& key, long long lo, long long hi) const {
    if (!value.is_number_integer()) fail(key, "must be an integer");
    const auto v = value.get<long long>();
    if (v < lo || v > hi) {
      fail(key, "is " + std::to_string(v) + ", outside " + std::to_string(lo) + ".." +
                    std::to_string(hi));
    }
    return v;
  }

  double number(const json& value, const std::string& key) const {
    if (!value.is_number()) fail(key, "must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  std::vector<double> numbers(const json& value, const std::string& key,
                              std::size_t expected) const {
    if (!value.is_array() || value.size() != expected) {
      fail(key, "must be an array of " + std::to_string(expected) + " numbers");
    }
    std::vector<double> out;
    out.reserve(expected);
    for (std::size_t i = 0; i < expected; ++i) {
      out.push_back(number(value[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  const json& array(const json& value, const std::string& key) const {
    if (!value.is_array()) fail(key, "must be an array");
    return value;
  }

  const std::string& source() const noexcept { return source_; }

 private:
  std::string source_;
};

// A metric that may be undefined: NaN is written as null.
json optionalNumber(double v) {
  return std::isnan(v) ? json(nullptr) : json(v);
}

json validationToJson(const std::optional<SurfaceValidation>& record) {
  if (!record) return nullptr;
  const SurfaceValidation& v = *record;
  return {{"method", "grouped_k_fold"},
          {"folds", v.folds},
          {"group_by", v.group_by.empty() ? json(nullptr) : json(v.group_by)},
          {"seed", v.seed},
          {"n", v.n},
          {"outside_training_bounds", v.outside_training_bounds},
          {"rmse", v.rmse},
          {"r2", optionalNumber(v.r2)},
          {"spearman", optionalNumber(v.spearman)},
          {"candidates", v.candidates},
          {"chosen_by_validation",
           {{"degree", v.degree_searched},
            {"bins_per_axis", v.bins_searched},
            {"ridge_lambda", v.ridge_searched}}}};
}

std::optional<SurfaceValidation> validationFromJson(const Reader& r, const json& value) {
  if (value.is_null()) return std::nullopt;
  if (!value.is_object()) r.fail("validation", "must be an object or null");
  constexpr long long kMaxCount = 1LL << 40;
  const auto key = [](const std::string& k) { return "validation." + k; };
  const auto member = [&](const std::string& k) -> const json& {
    return r.member(value, "validation", k);
  };
  const auto metric = [&](const std::string& k) {
    const json& m = member(k);
    return m.is_null() ? std::numeric_limits<double>::quiet_NaN() : r.number(m, key(k));
  };
  const auto flag = [&](const json& object, const std::string& k) {
    const json& b = r.member(object, "validation.chosen_by_validation", k);
    if (!b.is_boolean()) r.fail("validation.chosen_by_validation." + k, "must be true or false");
    return b.get<bool>();
  };
  const json& method = member("method");
  if (!method.is_string() || method.get<std::string>() != "grouped_k_fold") {
    r.fail(key("method"), "must be \"grouped_k_fold\"");
  }
  SurfaceValidation v;
  v.folds = static_cast<int>(r.integer(member("folds"), key("folds"), 2, kMaxCount));
  const json& group = member("group_by");
  if (!group.is_null() && (!group.is_string() || group.get<std::string>().empty())) {
    r.fail(key("group_by"), "must be a column name or null");
  }
  v.group_by = group.is_null() ? std::string() : group.get<std::string>();
  const json& seed = member("seed");
  if (!seed.is_number_unsigned()) r.fail(key("seed"), "must be an integer >= 0");
  v.seed = seed.get<std::uint64_t>();
  v.n = static_cast<std::size_t>(r.integer(member("n"), key("n"), 1, kMaxCount));
  v.outside_training_bounds = static_cast<std::size_t>(r.integer(member("outside_training_bounds"),
                                                                 key("outside_training_bounds"), 0,
                                                                 static_cast<long long>(v.n)));
  v.rmse = r.number(member("rmse"), key("rmse"));
  v.r2 = metric("r2");
  v.spearman = metric("spearman");
  v.candidates = static_cast<int>(
      r.integer(member("candidates"), key("candidates"), 1, std::numeric_limits<int>::max()));
  const json& chosen = member("chosen_by_validation");
  v.degree_searched = flag(chosen, "degree");
  v.bins_searched = flag(chosen, "bins_per_axis");
  v.ridge_searched = flag(chosen, "ridge_lambda");
  try {
    v.validate();
  } catch (const InputError& e) {
    throw InputError(r.source() + ": key 'validation': " + e.what());
  }
  return v;
}

json vectorToJson(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    out.push_back(v[i]);
  return out;
}

}  // namespace

std::string DecisionSurface::toJson() const {
  json doc;
  doc["format_version"] = kDecisionSurfaceFormatVersion;
  doc["kind"] = kKind;
  doc["description"] =
      "Predicted slip P = sum_t coefficients[t] * prod_i u_i^exponents[t][i], with "
      "u_i = (K_i - (lower_i + upper_i) / 2) / ((upper_i - lower_i) / 2) for the inputs in order";
  json inputs = json::array();
  for (const CoefficientId input : inputs_)
    inputs.push_back(std::string(inputName(input)));
  doc["inputs"] = inputs;
  doc["degree"] = basis_.degree();
  doc["training_bounds"] = {{"lower", vectorToJson(points_.lower)},
                            {"upper", vectorToJson(points_.upper)}};
  json exponents = json::array();
  for (int t = 0; t < basis_.size(); ++t) {
    json e = json::array();
    for (int v = 0; v < basis_.variables(); ++v)
      e.push_back(basis_.exponent(t, v));
    exponents.push_back(e);
  }
  doc["exponents"] = exponents;
  doc["coefficients"] = coefficients_;
  doc["prediction_clamp"] = clamp_ ? "training_range" : "none";
  doc["ridge_lambda"] = ridge_lambda_;
  doc["fit"] = {{"points", statistics_.points},
                {"terms", statistics_.terms},
                {"rank", statistics_.rank},
                {"rms_residual", statistics_.rms_residual},
                {"max_abs_residual", statistics_.max_abs_residual},
                {"condition_number", statistics_.condition_number}};
  json centres = json::array();
  for (Eigen::Index p = 0; p < points_.x.rows(); ++p) {
    centres.push_back(vectorToJson(points_.x.row(p).transpose()));
  }
  doc["training_points"] = {{"bins_per_axis", points_.bins_per_axis},
                            {"sample_count", points_.sample_count},
                            {"centres", centres},
                            {"mean_slip", vectorToJson(points_.slip)},
                            {"counts", points_.counts}};
  doc["validation"] = validationToJson(validation_);
  return doc.dump(2) + "\n";
}

void DecisionSurface::save(const std::filesystem::path& path) const {
  writeFileAtomically(path, toJson());
}

DecisionSurface DecisionSurface::load(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string() + ": cannot open decision surface file");
  std::ostringstream content;
  content << file.rdbuf();
  return fromJson(content.str(), path.string());
}

DecisionSurface DecisionSurface::fromJson(std::string_view text, const std::string& source) {
  const Reader r(source);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e309
    throw InputError(source + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw InputError(source + ": not a decision surface (not a JSON object)");

  // The version first: a newer file may have any layout.
  const json& version = r.member(doc, "", "format_version");
  if (!version.is_number_integer()) r.fail("format_version", "must be an integer");
  if (version.get<long long>() > kDecisionSurfaceFormatVersion) {
    throw InputError(source + ": format_version " + std::to_string(version.get<long long>()) +
                     " was written by a newer foothold; this build reads versions up to " +
                     std::to_string(kDecisionSurfaceFormatVersion));
  }
  const long long format_version =
      r.integer(version, "format_version", 1, kDecisionSurfaceFormatVersion);
  bool clamp = false;  // version 1 had no clamp
  if (format_version >= 2) {
    const json& mode = r.member(doc, "", "prediction_clamp");
    if (!mode.is_string() ||
        (mode.get<std::string>() != "training_range" && mode.get<std::string>() != "none")) {
      r.fail("prediction_clamp", "must be \"training_range\" or \"none\"");
    }
    clamp = mode.get<std::string>() == "training_range";
  }
  double ridge_lambda = 0.0;  // versions 1 and 2 had no ridge penalty
  std::optional<SurfaceValidation> validation;
  if (format_version >= 3) {
    ridge_lambda = r.number(r.member(doc, "", "ridge_lambda"), "ridge_lambda");
    if (ridge_lambda < 0.0) r.fail("ridge_lambda", "must be >= 0");
    validation = validationFromJson(r, r.member(doc, "", "validation"));
  }
  const json& kind = r.member(doc, "", "kind");
  if (!kind.is_string() || kind.get<std::string>() != kKind) {
    r.fail("kind", "must be \"" + std::string(kKind) + "\"");
  }

  TrainingPoints points;
  const json& inputs = r.array(r.member(doc, "", "inputs"), "inputs");
  if (inputs.empty() || inputs.size() > static_cast<std::size_t>(kCoefficientCount)) {
    r.fail("inputs", "must list 1..4 of K1..K4");
  }
  std::string input_list;
  for (const json& input : inputs) {
    if (!input.is_string()) r.fail("inputs", "must hold strings such as \"K1\"");
    input_list += (input_list.empty() ? "" : ",") + input.get<std::string>();
  }
  try {
    points.inputs = parseInputList(input_list);
  } catch (const InputError& e) {
    throw InputError(source + ": key 'inputs': " + e.what());
  }
  const std::size_t d = points.inputs.size();
  const int degree =
      static_cast<int>(r.integer(r.member(doc, "", "degree"), "degree", 0, kMaxPolynomialDegree));
  PolynomialBasis basis(static_cast<int>(d), degree);
  const auto m = static_cast<std::size_t>(basis.size());

  const json& bounds = r.member(doc, "", "training_bounds");
  const auto lower =
      r.numbers(r.member(bounds, "training_bounds", "lower"), "training_bounds.lower", d);
  const auto upper =
      r.numbers(r.member(bounds, "training_bounds", "upper"), "training_bounds.upper", d);
  points.lower = Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(d));
  points.upper = Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(d));
  for (std::size_t i = 0; i < d; ++i) {
    if (!(lower[i] < upper[i]) && degree > 0) {
      r.fail("training_bounds", "must have lower < upper for every input (input " +
                                    std::string(inputName(points.inputs[i])) + ")");
    }
  }

  const json& exponents = r.array(r.member(doc, "", "exponents"), "exponents");
  if (exponents.size() != m) {
    r.fail("exponents", "must list " + std::to_string(m) + " monomials for degree " +
                            std::to_string(degree) + " in " + std::to_string(d) + " inputs");
  }
  for (std::size_t t = 0; t < m; ++t) {
    const std::string key = "exponents[" + std::to_string(t) + "]";
    const json& e = r.array(exponents[t], key);
    if (e.size() != d) r.fail(key, "must have " + std::to_string(d) + " entries");
    for (std::size_t v = 0; v < d; ++v) {
      if (r.integer(e[v], key, 0, degree) !=
          basis.exponent(static_cast<int>(t), static_cast<int>(v))) {
        r.fail(key, "does not match this build's monomial order (see docs/learning.md)");
      }
    }
  }
  std::vector<double> coefficients =
      r.numbers(r.member(doc, "", "coefficients"), "coefficients", m);

  const json& fit = r.member(doc, "", "fit");
  FitStatistics statistics;
  constexpr long long kMaxCount = 1LL << 40;
  statistics.points = static_cast<int>(
      r.integer(r.member(fit, "fit", "points"), "fit.points", 0, std::numeric_limits<int>::max()));
  statistics.terms = static_cast<int>(
      r.integer(r.member(fit, "fit", "terms"), "fit.terms", 0, std::numeric_limits<int>::max()));
  statistics.rank = static_cast<int>(
      r.integer(r.member(fit, "fit", "rank"), "fit.rank", 0, std::numeric_limits<int>::max()));
  statistics.rms_residual = r.number(r.member(fit, "fit", "rms_residual"), "fit.rms_residual");
  statistics.max_abs_residual =
      r.number(r.member(fit, "fit", "max_abs_residual"), "fit.max_abs_residual");
  statistics.condition_number =
      r.number(r.member(fit, "fit", "condition_number"), "fit.condition_number");

  const json& tp = r.member(doc, "", "training_points");
  points.bins_per_axis = static_cast<int>(r.integer(
      r.member(tp, "training_points", "bins_per_axis"), "training_points.bins_per_axis", 0, 10000));
  points.sample_count =
      static_cast<std::size_t>(r.integer(r.member(tp, "training_points", "sample_count"),
                                         "training_points.sample_count", 0, kMaxCount));
  const json& centres =
      r.array(r.member(tp, "training_points", "centres"), "training_points.centres");
  const std::size_t n = centres.size();
  points.x.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (std::size_t p = 0; p < n; ++p) {
    const auto c = r.numbers(centres[p], "training_points.centres[" + std::to_string(p) + "]", d);
    for (std::size_t i = 0; i < d; ++i) {
      points.x(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(i)) = c[i];
    }
  }
  const auto slip =
      r.numbers(r.member(tp, "training_points", "mean_slip"), "training_points.mean_slip", n);
  points.slip = Eigen::Map<const Eigen::VectorXd>(slip.data(), static_cast<Eigen::Index>(n));
  const json& counts = r.member(tp, "training_points", "counts");
  if (!counts.is_array() || counts.size() != n) {
    r.fail("training_points.counts", "must be an array of " + std::to_string(n) + " integers");
  }
  for (const json& count : counts) {
    points.counts.push_back(static_cast<int>(
        r.integer(count, "training_points.counts", 1, std::numeric_limits<int>::max())));
  }
  DecisionSurface surface(std::move(points), std::move(basis), std::move(coefficients), statistics,
                          clamp, ridge_lambda);
  surface.validation_ = std::move(validation);
  return surface;
}

}  // namespace foothold
