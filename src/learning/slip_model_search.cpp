#include "foothold/learning/slip_model_search.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// The fold of every dataset row, through its source row.
std::vector<int> foldsOfRows(const SampleSet& samples, const SlipDataset& data,
                             const FoldAssignment& assignment) {
  if (data.source_rows.size() != data.rows()) {
    throw InputError("slip model cross-validation: the dataset has " +
                     std::to_string(data.source_rows.size()) + " source rows for " +
                     std::to_string(data.rows()) + " rows");
  }
  std::vector<int> fold(data.rows());
  for (std::size_t r = 0; r < data.rows(); ++r) {
    const std::size_t s = data.source_rows[r];
    if (s >= samples.size() || samples.samples[s].slip != data.slip[r]) {
      throw InputError("slip model cross-validation: dataset row " + std::to_string(r) +
                       " is not sample " + std::to_string(s) +
                       " of these samples (the dataset was made from another sample set)");
    }
    fold[r] = assignment.fold[s];
  }
  return fold;
}

// Cross-validates `options` with each of `lambdas` (one result per λ): every
// fold's basis and normal equations are built once for all of them.
std::vector<SlipModelCrossValidation> crossValidateOnFolds(const SlipDataset& data,
                                                           const SlipModelOptions& options,
                                                           std::span<const double> lambdas,
                                                           const CrossValidationOptions& cv,
                                                           const FoldAssignment& assignment,
                                                           const std::vector<int>& fold_of_row) {
  std::vector<SlipModelCrossValidation> out(lambdas.size());
  for (SlipModelCrossValidation& v : out) {
    v.options = cv;
    v.groups = assignment.groups;
    v.predictions.assign(data.rows(), 0.0);
  }
  SlipDataset training;
  training.input_names = data.input_names;
  for (int f = 0; f < assignment.folds; ++f) {
    training.inputs.clear();
    training.slip.clear();
    training.source_rows.clear();
    for (std::size_t r = 0; r < data.rows(); ++r) {
      if (fold_of_row[r] == f) continue;
      const std::span<const double> x = data.row(r);
      training.inputs.insert(training.inputs.end(), x.begin(), x.end());
      training.slip.push_back(data.slip[r]);
      training.source_rows.push_back(data.source_rows[r]);
    }
    const auto groups_held_out = static_cast<std::size_t>(
        std::count(assignment.group_folds.begin(), assignment.group_folds.end(), f));
    const std::string where = "slip model cross-validation fold " + std::to_string(f + 1) + " of " +
                              std::to_string(assignment.folds) + " (training on " +
                              std::to_string(training.rows()) + " rows of " +
                              std::to_string(assignment.groups - groups_held_out) + " groups)";
    const std::vector<SlipModel> models = [&] {
      try {
        return SlipModel::fitForLambdas(training, options, lambdas);
      } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
      }
    }();
    for (std::size_t k = 0; k < models.size(); ++k) {
      const SlipModel& model = models[k];
      SlipModelCrossValidation& v = out[k];
      v.basis_size = std::max(v.basis_size, model.basisSize());
      for (std::size_t r = 0; r < data.rows(); ++r) {
        if (fold_of_row[r] != f) continue;
        const double p = model.predict(data.row(r));
        if (!std::isfinite(p)) {
          throw InputError(where + ": the prediction of row " + std::to_string(r) +
                           " is not finite");
        }
        v.predictions[r] = p;
      }
    }
  }
  for (SlipModelCrossValidation& v : out)
    v.quality = predictionQuality(v.predictions, data.slip);
  return out;
}

// Candidates that differ in λ alone share their folds' normal equations.
bool sameBasis(const SlipModelOptions& a, const SlipModelOptions& b) noexcept {
  if (a.basis != b.basis || a.clamp != b.clamp) return false;
  if (a.basis == SlipBasisKind::kPolynomial) return a.degree == b.degree;
  if (a.basis == SlipBasisKind::kBoostedTrees) {
    const TreeEnsembleOptions& x = a.trees;
    const TreeEnsembleOptions& y = b.trees;
    return x.trees == y.trees && x.max_depth == y.max_depth && x.learning_rate == y.learning_rate &&
           x.min_child_weight == y.min_child_weight && x.subsample == y.subsample &&
           x.column_sample == y.column_sample && x.l2_penalty == y.l2_penalty && x.seed == y.seed;
  }
  return a.knots == b.knots && a.interactions == b.interactions;
}

// True when a is the simpler model: fewer basis functions, then a larger λ.
bool simpler(const SlipModelCandidate& a, const SlipModelCandidate& b) {
  if (a.basis_size != b.basis_size) return a.basis_size < b.basis_size;
  return a.options.ridge_lambda > b.options.ridge_lambda;
}

bool qualifies(const SlipModelCandidate& c) {
  return c.validated() && !std::isnan(c.quality.r2);
}

}  // namespace

SlipModelCrossValidation crossValidateSlipModel(const SampleSet& samples, const SlipDataset& data,
                                                const SlipModelOptions& options,
                                                const CrossValidationOptions& cv) {
  options.validate();
  const FoldAssignment assignment = assignFolds(samples, cv);
  return crossValidateOnFolds(data, options, std::span<const double>(&options.ridge_lambda, 1), cv,
                              assignment, foldsOfRows(samples, data, assignment))
      .front();
}

std::vector<SlipModelOptions> defaultSlipModelGrid() {
  std::vector<SlipModelOptions> bases;
  for (const int degree : {1, 2}) {
    SlipModelOptions o;
    o.basis = SlipBasisKind::kPolynomial;
    o.degree = degree;
    bases.push_back(o);
  }
  struct Hinge {
    int knots;
    bool interactions;
  };
  for (const Hinge hinge : {Hinge{4, false}, Hinge{8, false}, Hinge{4, true}}) {
    SlipModelOptions o;
    o.basis = SlipBasisKind::kHinge;
    o.knots = hinge.knots;
    o.interactions = hinge.interactions;
    bases.push_back(o);
  }
  std::vector<SlipModelOptions> grid;
  for (const SlipModelOptions& base : bases) {
    for (const double lambda : {1e-4, 1e-3, 1e-2, 1e-1, 1.0}) {
      SlipModelOptions o = base;
      o.ridge_lambda = lambda;
      grid.push_back(o);
    }
  }
  return grid;
}

std::vector<SlipModelOptions> boostedTreesGrid() {
  std::vector<SlipModelOptions> grid;
  for (const int depth : {3, 4, 6}) {
    for (const int trees : {200, 400}) {
      SlipModelOptions o;
      o.basis = SlipBasisKind::kBoostedTrees;
      o.trees.max_depth = depth;
      o.trees.trees = trees;
      grid.push_back(o);
    }
  }
  return grid;
}

std::optional<std::size_t> chooseSlipModelCandidate(
    const std::vector<SlipModelCandidate>& candidates) {
  std::optional<double> top;
  for (const SlipModelCandidate& c : candidates) {
    if (qualifies(c) && (!top || c.quality.r2 > *top)) top = c.quality.r2;
  }
  if (!top) return std::nullopt;
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const SlipModelCandidate& c = candidates[i];
    if (!qualifies(c) || c.quality.r2 < *top - kSlipModelR2Tie) continue;
    if (!best || simpler(c, candidates[*best])) best = i;
  }
  return best;
}

std::vector<std::size_t> slipModelFinalists(const SlipModelSearch& search) {
  std::vector<std::size_t> finalists;
  if (search.best >= search.candidates.size()) return finalists;
  finalists.push_back(search.best);
  const SlipModelOptions& chosen = search.candidates[search.best].options;
  for (std::size_t i = 0; i < search.candidates.size(); ++i) {
    const SlipModelCandidate& c = search.candidates[i];
    if (i != search.best && c.validated() && sameBasis(c.options, chosen) &&
        c.options.ridge_lambda != chosen.ridge_lambda) {
      finalists.push_back(i);
    }
  }
  return finalists;
}

SlipModelSearch searchSlipModel(const SampleSet& samples, const SlipDataset& data,
                                const std::vector<SlipModelOptions>& grid,
                                const CrossValidationOptions& cv) {
  if (grid.empty()) throw InputError("slip model search: no candidate options to try");
  for (std::size_t i = 0; i < grid.size(); ++i) {
    try {
      grid[i].validate();
    } catch (const InputError& e) {
      throw InputError("slip model search: candidate " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  const FoldAssignment assignment = assignFolds(samples, cv);
  const std::vector<int> fold_of_row = foldsOfRows(samples, data, assignment);
  SlipModelSearch search;
  search.candidates.resize(grid.size());
  std::vector<char> done(grid.size(), 0);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (done[i]) continue;
    // Candidate i and every later one with the same basis, validated together.
    std::vector<std::size_t> members;
    std::vector<double> lambdas;
    for (std::size_t j = i; j < grid.size(); ++j) {
      if (!done[j] && sameBasis(grid[i], grid[j])) {
        members.push_back(j);
        lambdas.push_back(grid[j].ridge_lambda);
        done[j] = 1;
      }
    }
    const auto validate = [&](std::size_t begin, std::size_t count) {
      const std::vector<SlipModelCrossValidation> results = crossValidateOnFolds(
          data, grid[i], std::span<const double>(lambdas).subspan(begin, count), cv, assignment,
          fold_of_row);
      for (std::size_t k = 0; k < count; ++k) {
        SlipModelCandidate& c = search.candidates[members[begin + k]];
        c.quality = results[k].quality;
        c.basis_size = results[k].basis_size;
      }
    };
    for (const std::size_t j : members)
      search.candidates[j].options = grid[j];
    try {
      validate(0, members.size());
    } catch (const InputError&) {
      // Some λ failed: validate each alone, so that each has its own outcome.
      for (std::size_t k = 0; k < members.size(); ++k) {
        try {
          validate(k, 1);
        } catch (const InputError& e) {
          search.candidates[members[k]].failure = e.what();
        }
      }
    }
  }
  const std::optional<std::size_t> best = chooseSlipModelCandidate(search.candidates);
  if (!best) {
    const auto failed = std::find_if(search.candidates.begin(), search.candidates.end(),
                                     [](const SlipModelCandidate& c) { return !c.validated(); });
    const std::string why = failed == search.candidates.end()
                                ? "r2 undefined: every slip is the same"
                                : describe(failed->options) + ": " + failed->failure;
    throw InputError("slip model search: none of the " + std::to_string(search.candidates.size()) +
                     " candidates could be validated (" + why + ")");
  }
  search.best = *best;
  search.validation.folds = cv.folds;
  search.validation.group_by = cv.group_by;
  search.validation.seed = cv.seed;
  search.validation.quality = search.candidates[*best].quality;
  search.validation.candidates = grid.size();
  return search;
}

}  // namespace foothold
