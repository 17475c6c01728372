// Slip samples, learning and the two learned slip predictors:
// foothold.Samples, foothold.learn (as `foothold learn`), foothold.Surface
// (the paper's decision surface over K1..K4), foothold.SlipModel (the
// descriptor model `foothold train` writes) and foothold.load_model.
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/learning/coefficient_id.hpp"
#include "foothold/learning/cross_validation.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/hyperparameter_search.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/learning/shared_variance.hpp"
#include "foothold/learning/slip_model.hpp"

namespace foothold::python {
namespace {

// pybind11 holds shared_ptr<T> (not <const T>); every method is const.
using SurfacePtr = std::shared_ptr<DecisionSurface>;
using ModelPtr = std::shared_ptr<SlipModel>;

std::vector<CoefficientId> inputList(const py::object& inputs) {
  if (py::isinstance<py::str>(inputs)) return parseInputList(inputs.cast<std::string>());
  std::string text;
  for (const py::handle item : inputs) {
    if (!text.empty()) text += ',';
    text += std::string(py::str(item));
  }
  return parseInputList(text);
}

// ---------------------------------------------------------------------------
// Samples

SampleSet samplesFromArrays(const py::object& k, const py::object& slip, const py::object& labels) {
  const DoubleArray ka = DoubleArray::ensure(k);
  const DoubleArray sa = DoubleArray::ensure(slip);
  if (!ka || !sa || ka.ndim() != 2 || ka.shape(1) != 4 || sa.ndim() != 1 ||
      sa.shape(0) != ka.shape(0)) {
    PyErr_Clear();
    throw InputError(
        "samples: expected k as an n x 4 array (K1..K4, NaN where not recorded) "
        "and slip as n values");
  }
  SampleSet set;
  const auto n = static_cast<std::size_t>(sa.shape(0));
  set.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    set.samples[i] = {{ka.at(r, 0), ka.at(r, 1), ka.at(r, 2), ka.at(r, 3)}, sa.at(r)};
  }
  if (!labels.is_none()) {
    const py::dict columns = labels.cast<py::dict>();
    std::vector<std::vector<std::string>> values;
    for (const auto& [name, column] : columns) {
      set.label_names.emplace_back(py::str(name));
      std::vector<std::string> fields;
      for (const py::handle v : column)
        fields.emplace_back(py::str(v));
      if (fields.size() != n) {
        throw InputError("labels: column '" + set.label_names.back() + "' has " +
                         std::to_string(fields.size()) + " values, the samples " +
                         std::to_string(n));
      }
      values.push_back(std::move(fields));
    }
    set.labels.reserve(n * values.size());
    for (std::size_t i = 0; i < n; ++i) {
      for (const auto& column : values)
        set.labels.push_back(column[i]);
    }
  }
  return set;
}

py::array_t<double> sampleK(const SampleSet& s) {
  py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t{4}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::array<double, 4> k = asArray(s.samples[i].k);
    for (int c = 0; c < 4; ++c)
      v(static_cast<py::ssize_t>(i), c) = k[static_cast<std::size_t>(c)];
  }
  return out;
}

py::dict sampleLabels(const SampleSet& s) {
  py::dict out;
  const std::size_t columns = s.label_names.size();
  for (std::size_t c = 0; c < columns; ++c) {
    py::list values;
    for (std::size_t i = 0; i < s.size(); ++i)
      values.append(s.labels[i * columns + c]);
    out[py::str(s.label_names[c])] = values;
  }
  return out;
}

SampleSet samplesArgument(const py::object& samples, const std::vector<CoefficientId>& inputs) {
  if (py::isinstance<SampleSet>(samples)) return samples.cast<SampleSet>();
  return loadSampleSet(toPath(samples), inputs);
}

// ---------------------------------------------------------------------------
// learn: the logic of `foothold learn`

SurfacePtr learn(const py::object& samples_arg, const py::object& inputs_arg,
                 std::optional<int> bins_arg, std::optional<int> degree_arg,
                 std::optional<double> ridge_arg, const std::string& solver, bool clamp, int folds,
                 const std::optional<std::string>& group_by, std::uint64_t cv_seed) {
  const std::vector<CoefficientId> inputs = inputList(inputs_arg);
  if (ridge_arg && !(std::isfinite(*ridge_arg) && *ridge_arg >= 0.0)) {
    throw InputError("ridge: " + std::string(py::str(py::float_(*ridge_arg))) +
                     " is not a finite number >= 0");
  }
  if (folds < 0 || folds == 1) {
    throw InputError("folds: " + std::to_string(folds) +
                     " is not a number of folds (at least 2, or 0 for no validation)");
  }
  FitOptions fit;
  fit.degree = degree_arg.value_or(fit.degree);
  fit.ridge_lambda = ridge_arg.value_or(fit.ridge_lambda);
  if (solver == "qr") {
    fit.solver = LeastSquaresSolver::kColumnPivotingQr;
  } else if (solver == "svd") {
    fit.solver = LeastSquaresSolver::kSvd;
  } else {
    throw InputError("solver: '" + solver + "' is not one of qr, svd");
  }
  fit.clamp_to_training_range = clamp;
  fit.validate();
  DiscretiserParams bins;
  bins.bins_per_axis = bins_arg.value_or(bins.bins_per_axis);
  bins.validate();
  CrossValidationOptions cv;
  cv.folds = std::max(folds, 2);
  cv.group_by = group_by.value_or(std::string());
  cv.seed = cv_seed;

  const SampleSet samples = samplesArgument(samples_arg, inputs);
  py::gil_scoped_release release;
  const bool validate = folds > 0;
  const bool search = validate && !(degree_arg && bins_arg && ridge_arg);
  std::optional<SurfaceValidation> record;
  if (search) {
    HyperparameterGrid grid;
    if (degree_arg) grid.degrees = {*degree_arg};
    if (bins_arg) grid.bins_per_axis = {*bins_arg};
    if (ridge_arg) grid.ridge_lambdas = {*ridge_arg};
    const HyperparameterSearch result = searchHyperparameters(samples, inputs, grid, fit, cv);
    const HyperparameterCandidate& best = result.chosen();
    fit.degree = best.degree;
    fit.ridge_lambda = best.ridge_lambda;
    bins.bins_per_axis = best.bins_per_axis;
    record = surfaceValidation(result);
  }
  DecisionSurface surface = DecisionSurface::fit(discretiseSamples(samples, inputs, bins), fit);
  if (validate && !search)
    record = surfaceValidation(crossValidate(samples, inputs, bins, fit, cv));
  if (record) surface = surface.withValidation(*record);
  return std::make_shared<DecisionSurface>(std::move(surface));
}

// ---------------------------------------------------------------------------
// Predictions on arrays

// The columns K1..K4 of `k` (a dict of arrays of one shape, or an array whose
// last axis is K1..K4), with the shape of one column.
struct Columns {
  std::vector<DoubleArray> keep;
  std::array<const double*, kCoefficientCount> columns{};
  std::vector<py::ssize_t> shape;
  std::size_t count = 0;
  std::vector<double> storage;  // the columns of a stacked array
};

Columns terrainColumns(const py::object& k, const std::vector<CoefficientId>& needed) {
  Columns out;
  if (py::isinstance<py::dict>(k)) {
    const py::dict d = k.cast<py::dict>();
    for (const CoefficientId input : needed) {
      const py::str name(std::string(inputName(input)));
      if (!d.contains(name)) {
        throw InputError("k: no column " + std::string(name) + " (the surface reads " +
                         formatInputList(needed) + ")");
      }
      DoubleArray a = DoubleArray::ensure(d[name]);
      if (!a) {
        PyErr_Clear();
        throw InputError("k: column " + std::string(name) + " is not an array of numbers");
      }
      const std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
      if (out.keep.empty()) {
        out.shape = shape;
        out.count = static_cast<std::size_t>(a.size());
      } else if (shape != out.shape) {
        throw InputError("k: column " + std::string(name) + " differs in shape from " +
                         std::string(inputName(needed.front())));
      }
      out.columns[static_cast<std::size_t>(input)] = a.data();
      out.keep.push_back(std::move(a));
    }
    return out;
  }
  const DoubleArray a = DoubleArray::ensure(k);
  if (!a || a.ndim() < 1 || a.shape(a.ndim() - 1) != kCoefficientCount) {
    PyErr_Clear();
    throw InputError("k: expected a dict of arrays K1..K4 or an array whose last axis is K1..K4");
  }
  out.shape.assign(a.shape(), a.shape() + a.ndim() - 1);
  out.count = static_cast<std::size_t>(a.size()) / kCoefficientCount;
  out.storage.resize(out.count * kCoefficientCount);
  for (std::size_t i = 0; i < out.count; ++i) {
    for (std::size_t c = 0; c < kCoefficientCount; ++c) {
      out.storage[c * out.count + i] = a.data()[i * kCoefficientCount + c];
    }
  }
  for (std::size_t c = 0; c < kCoefficientCount; ++c) {
    out.columns[c] = out.storage.data() + c * out.count;
  }
  return out;
}

py::tuple surfacePredict(const DecisionSurface& surface, const py::object& k) {
  const Columns c = terrainColumns(k, surface.inputs());
  py::array_t<double> p(c.shape);
  py::array_t<std::uint8_t> inside(c.shape);
  surface.evaluateColumns(c.columns, c.count, p.mutable_data(), inside.mutable_data());
  return py::make_tuple(p, inside.attr("view")("bool"));
}

py::array_t<double> modelPredict(const SlipModel& model, const py::object& x) {
  const std::vector<std::string>& names = model.inputNames();
  std::vector<DoubleArray> keep;
  std::vector<std::span<const double>> columns;
  std::vector<py::ssize_t> shape;
  std::vector<double> storage;
  if (py::isinstance<py::dict>(x)) {
    const py::dict d = x.cast<py::dict>();
    for (const std::string& name : names) {
      if (!d.contains(name)) throw InputError("x: no column " + name + " (the model reads it)");
      DoubleArray a = DoubleArray::ensure(d[py::str(name)]);
      if (!a) {
        PyErr_Clear();
        throw InputError("x: column " + name + " is not an array of numbers");
      }
      const std::vector<py::ssize_t> s(a.shape(), a.shape() + a.ndim());
      if (keep.empty()) {
        shape = s;
      } else if (s != shape) {
        throw InputError("x: column " + name + " differs in shape from " + names.front());
      }
      columns.emplace_back(a.data(), static_cast<std::size_t>(a.size()));
      keep.push_back(std::move(a));
    }
  } else {
    const DoubleArray a = DoubleArray::ensure(x);
    if (!a || a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != names.size()) {
      PyErr_Clear();
      throw InputError("x: expected a dict of arrays by input name or an n x " +
                       std::to_string(names.size()) + " array in input_names order");
    }
    const auto n = static_cast<std::size_t>(a.shape(0));
    shape = {a.shape(0)};
    storage.resize(n * names.size());
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t c = 0; c < names.size(); ++c) {
        storage[c * n + i] = a.data()[i * names.size() + c];
      }
    }
    for (std::size_t c = 0; c < names.size(); ++c)
      columns.emplace_back(storage.data() + c * n, n);
  }
  py::array_t<double> out(shape);
  model.predictColumns(columns,
                       std::span<double>(out.mutable_data(), static_cast<std::size_t>(out.size())));
  return out;
}

py::object surfaceValidationDict(const std::optional<SurfaceValidation>& v) {
  if (!v) return py::none();
  py::dict d;
  d["folds"] = v->folds;
  d["group_by"] = v->group_by;
  d["seed"] = v->seed;
  d["n"] = v->n;
  d["outside_training_bounds"] = v->outside_training_bounds;
  d["rmse"] = v->rmse;
  d["r2"] = v->r2;
  d["spearman"] = v->spearman;
  d["candidates"] = v->candidates;
  d["degree_searched"] = v->degree_searched;
  d["bins_searched"] = v->bins_searched;
  d["ridge_searched"] = v->ridge_searched;
  return d;
}

py::object modelValidationDict(const std::optional<SlipModelValidation>& v) {
  if (!v) return py::none();
  py::dict d;
  d["folds"] = v->folds;
  d["group_by"] = v->group_by;
  d["seed"] = v->seed;
  d["n"] = v->quality.n;
  d["rmse"] = v->quality.rmse;
  d["r2"] = v->quality.r2;
  d["spearman"] = v->quality.spearman;
  d["candidates"] = v->candidates;
  return d;
}

py::array_t<double> vectorArray(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> spanArray(std::span<const double> v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

}  // namespace

void bindLearning(py::module_& m) {
  py::class_<SampleSet>(m, "Samples",
                        "Slip samples: K1..K4 of the cell a foot landed on, the slip measured "
                        "over that stance, and descriptive columns (trial, leg, descriptors, ...) "
                        "kept as text.")
      .def(py::init(&samplesFromArrays), py::arg("k"), py::arg("slip"),
           py::arg("labels") = py::none(),
           "k: n x 4 array K1..K4 (NaN where not recorded); slip: n values; labels: dict of "
           "descriptive columns, n values each (written as text).")
      .def_static(
          "load",
          [](const py::object& path, const py::object& inputs) {
            return loadSampleSet(toPath(path), inputList(inputs));
          },
          py::arg("path"), py::kw_only(), py::arg("inputs") = "K1,K2",
          "Reads a sample CSV (header K1,K2,K3,K4,slip[,...], any order); the columns of "
          "`inputs` and slip must be finite numbers on every line.")
      .def(
          "save",
          [](const SampleSet& s, const py::object& path) { saveSampleSet(s, toPath(path)); },
          py::arg("path"), "Writes K1,K2,K3,K4,slip and the descriptive columns, atomically.")
      .def_property_readonly("k", &sampleK, "n x 4 array K1..K4 (a copy).")
      .def_property_readonly(
          "slip",
          [](const SampleSet& s) {
            py::array_t<double> out(static_cast<py::ssize_t>(s.size()));
            for (std::size_t i = 0; i < s.size(); ++i) {
              out.mutable_at(static_cast<py::ssize_t>(i)) = s.samples[i].slip;
            }
            return out;
          },
          "The slip of each sample [-] (a copy).")
      .def_property_readonly("labels", &sampleLabels,
                             "The descriptive columns: a dict of lists of str.")
      .def("__len__", &SampleSet::size);

  py::class_<DecisionSurface, SurfacePtr>(
      m, "Surface",
      "A decision surface: predicted slip as a least-squares polynomial in some of K1..K4 "
      "(docs/learning.md), as `foothold learn` writes it.")
      .def_static(
          "load",
          [](const py::object& path) {
            return std::make_shared<DecisionSurface>(DecisionSurface::load(toPath(path)));
          },
          py::arg("path"))
      .def_static(
          "from_json",
          [](const std::string& text) {
            return std::make_shared<DecisionSurface>(DecisionSurface::fromJson(text, "JSON text"));
          },
          py::arg("text"))
      .def(
          "save", [](const DecisionSurface& s, const py::object& path) { s.save(toPath(path)); },
          py::arg("path"), "Writes the surface's JSON file atomically.")
      .def("to_json", &DecisionSurface::toJson)
      .def("predict", &surfacePredict, py::arg("k"),
           "Predicted slip P and whether each point lies inside the training bounds, for k a "
           "dict of arrays K1..K4 of one shape (as coefficients() returns; only the surface's "
           "inputs are read) or an array whose last axis is K1..K4. Returns (P, inside).")
      .def_property_readonly("inputs",
                             [](const DecisionSurface& s) {
                               std::vector<std::string> names;
                               for (const CoefficientId i : s.inputs())
                                 names.emplace_back(inputName(i));
                               return names;
                             })
      .def_property_readonly("degree", &DecisionSurface::degree)
      .def_property_readonly("ridge_lambda", &DecisionSurface::ridgeLambda)
      .def_property_readonly(
          "coefficients", [](const DecisionSurface& s) { return spanArray(s.coefficients()); },
          "Coefficients of the monomials in the inputs scaled to [-1, 1], in basis order.")
      .def_property_readonly("lower_bounds",
                             [](const DecisionSurface& s) { return vectorArray(s.lowerBounds()); })
      .def_property_readonly("upper_bounds",
                             [](const DecisionSurface& s) { return vectorArray(s.upperBounds()); })
      .def_property_readonly(
          "prediction_range",
          [](const DecisionSurface& s) -> py::object {
            if (!s.clampsPredictions()) return py::none();
            return py::make_tuple(s.predictionLower(), s.predictionUpper());
          },
          "(min, max) predictions are clamped to, or None when unclamped.")
      .def_property_readonly("statistics",
                             [](const DecisionSurface& s) {
                               const FitStatistics& f = s.statistics();
                               py::dict d;
                               d["points"] = f.points;
                               d["terms"] = f.terms;
                               d["rank"] = f.rank;
                               d["rms_residual"] = f.rms_residual;
                               d["max_abs_residual"] = f.max_abs_residual;
                               d["condition_number"] = f.condition_number;
                               return d;
                             })
      .def_property_readonly("validation", [](const DecisionSurface& s) {
        return surfaceValidationDict(s.validation());
      });

  m.def("learn", &learn, py::arg("samples"), py::arg("inputs"), py::kw_only(),
        py::arg("bins") = py::none(), py::arg("degree") = py::none(), py::arg("ridge") = py::none(),
        py::arg("solver") = "qr", py::arg("clamp") = true,
        py::arg("folds") = CrossValidationOptions{}.folds,
        py::arg("group_by") = CrossValidationOptions{}.group_by,
        py::arg("cv_seed") = kDefaultCrossValidationSeed,
        "Fits a decision surface to slip samples (a Samples or a sample CSV path) over "
        "`inputs` ('K1,K2' or ['K1', 'K2']), as `foothold learn` does: the samples are binned, "
        "the bin means fitted by least squares, and the out-of-sample quality measured by "
        "grouped k-fold cross-validation (folds; whole groups of group_by held out, None: "
        "single samples); bins, degree and ridge not given are chosen by it from degree "
        "1..4 x bins 5,8,10,15 x ridge 0,0.001,0.01,0.1 (with folds=0: 10 bins, degree 3, "
        "ridge 0, no validation). clamp: limit P to the training slip range. Returns a Surface.");

  py::class_<SlipModel, ModelPtr>(
      m, "SlipModel",
      "A slip model: predicted slip as a ridge regression over named inputs (terrain "
      "descriptors and K1..K4), as `foothold train` writes it (the shipped learned model).")
      .def_static(
          "load",
          [](const py::object& path) {
            return std::make_shared<SlipModel>(loadSlipModel(toPath(path)));
          },
          py::arg("path"))
      .def_static(
          "from_json",
          [](const std::string& text) {
            return std::make_shared<SlipModel>(SlipModel::fromJson(text, "JSON text"));
          },
          py::arg("text"))
      .def_static(
          "fit",
          [](const py::object& samples, const std::vector<std::string>& inputs,
             const std::string& basis, int degree, int knots, bool interactions, double ridge,
             bool clamp, int trees, int depth, double learning_rate) {
            SlipModelOptions options;
            if (basis == "hinge") {
              options.basis = SlipBasisKind::kHinge;
            } else if (basis == "polynomial") {
              options.basis = SlipBasisKind::kPolynomial;
            } else if (basis == "boosted_trees") {
              options.basis = SlipBasisKind::kBoostedTrees;
            } else {
              throw InputError("basis: '" + basis +
                               "' is not one of hinge, polynomial, boosted_trees");
            }
            options.trees.trees = trees;
            options.trees.max_depth = depth;
            options.trees.learning_rate = learning_rate;
            options.degree = degree;
            options.knots = knots;
            options.interactions = interactions;
            options.ridge_lambda = ridge;
            options.clamp = clamp;
            options.validate();
            std::vector<CoefficientId> k_inputs;
            for (const std::string& name : inputs) {
              if (name.size() == 2 && (name[0] == 'K' || name[0] == 'k')) {
                k_inputs.push_back(parseInput(name));
              }
            }
            const SampleSet set = samplesArgument(samples, k_inputs);
            py::gil_scoped_release release;
            return std::make_shared<SlipModel>(
                SlipModel::fit(slipDatasetFromSamples(set, inputs), options));
          },
          py::arg("samples"), py::arg("inputs"), py::kw_only(), py::arg("basis") = "hinge",
          py::arg("degree") = SlipModelOptions{}.degree,
          py::arg("knots") = SlipModelOptions{}.knots, py::arg("interactions") = false,
          py::arg("ridge") = SlipModelOptions{}.ridge_lambda, py::arg("clamp") = true,
          py::arg("trees") = TreeEnsembleOptions{}.trees,
          py::arg("depth") = TreeEnsembleOptions{}.max_depth,
          py::arg("learning_rate") = TreeEnsembleOptions{}.learning_rate,
          "Fits a model to every sample (a Samples or a sample CSV path) over `inputs` "
          "(K1..K4 or descriptive columns holding numbers); basis 'hinge' (knots per input, "
          "optional pairwise interactions) or 'polynomial' (degree 1..3) with ridge penalty "
          "`ridge`, or 'boosted_trees' (`trees` trees of depth `depth`, shrinkage "
          "`learning_rate`). No validation: see `foothold train` for the search.")
      .def(
          "save",
          [](const SlipModel& s, const py::object& path) { saveSlipModel(s, toPath(path)); },
          py::arg("path"), "Writes the model's JSON file atomically.")
      .def("to_json", &SlipModel::toJson)
      .def("predict", &modelPredict, py::arg("x"),
           "Predicted slip for x a dict of arrays by input name (all of one shape; "
           "descriptors() and coefficients() give them) or an n x len(input_names) array.")
      .def_property_readonly("input_names", &SlipModel::inputNames)
      .def_property_readonly("coefficients",
                             [](const SlipModel& s) { return spanArray(s.coefficients()); })
      .def_property_readonly("training_slip_range",
                             [](const SlipModel& s) {
                               return py::make_tuple(s.trainingSlipMin(), s.trainingSlipMax());
                             })
      .def_property_readonly("options",
                             [](const SlipModel& s) {
                               py::dict d;
                               d["description"] = describe(s.options());
                               d["basis"] = s.options().basis == SlipBasisKind::kHinge ? "hinge"
                                            : s.options().basis == SlipBasisKind::kPolynomial
                                                ? "polynomial"
                                                : "boosted_trees";
                               d["trees"] = s.options().trees.trees;
                               d["depth"] = s.options().trees.max_depth;
                               d["learning_rate"] = s.options().trees.learning_rate;
                               d["degree"] = s.options().degree;
                               d["knots"] = s.options().knots;
                               d["interactions"] = s.options().interactions;
                               d["ridge"] = s.options().ridge_lambda;
                               d["clamp"] = s.options().clamp;
                               return d;
                             })
      .def_property_readonly("validation",
                             [](const SlipModel& s) { return modelValidationDict(s.validation()); })
      .def_property_readonly(
          "selection",
          [](const SlipModel& s) -> py::object {
            if (!s.selection()) return py::none();
            const SlipModelSelection& r = *s.selection();
            py::dict d;
            d["k"] = r.k;
            d["candidates"] = r.candidates;
            d["scores"] = r.scores;
            d["walks"] = r.walks;
            d["seed"] = r.seed;
            return d;
          },
          "How the weight k of K4 was chosen by walking in training (k, candidates, scores, "
          "walks, seed), or None; a Selector of the model uses k unless given another.")
      .def_property_readonly("provenance", [](const SlipModel& s) {
        py::dict d;
        d["command"] = s.provenance().command;
        d["data_digest"] = s.provenance().data_digest;
        d["samples"] = s.provenance().samples;
        d["groups"] = s.provenance().groups;
        return d;
      });

  m.def(
      "load_model",
      [](const py::object& path) -> py::object {
        const std::string file = toPath(path);
        if (modelFileKind(file) == kSlipModelKind) {
          return py::cast(std::make_shared<SlipModel>(loadSlipModel(file)));
        }
        return py::cast(std::make_shared<DecisionSurface>(DecisionSurface::load(file)));
      },
      py::arg("path"),
      "A SlipModel or a Surface, by the file's kind (as --planner FILE reads it).");
  // The Python wrapper (foothold.shared_variance) numbers any group labels.
  m.def(
      "_shared_variance",
      [](const std::vector<double>& values, const std::vector<std::size_t>& group_ids) {
        const SharedVariance s = sharedVariance(values, group_ids);
        py::dict d;
        d["intraclass_correlation"] = s.intraclass_correlation;
        d["others_correlation"] = s.others_correlation;
        d["groups"] = s.groups;
        d["samples"] = s.samples;
        return d;
      },
      py::arg("values"), py::arg("group_ids"));
}

}  // namespace foothold::python
