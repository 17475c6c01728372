#include "foothold/learning/hyperparameter_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

template <typename T>
void checkList(const std::vector<T>& values, const char* what) {
  if (values.empty()) throw InputError(std::string("hyperparameter grid: no ") + what + " to try");
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        std::ostringstream v;
        v << values[i];
        throw InputError(std::string("hyperparameter grid: ") + what + " " + v.str() +
                         " is listed twice");
      }
    }
  }
}

bool qualifies(const HyperparameterCandidate& c) {
  return c.validated() && !std::isnan(c.quality.r2);
}

// True when a is the simpler model: lower degree, then fewer bins, then larger λ.
bool simpler(const HyperparameterCandidate& a, const HyperparameterCandidate& b) {
  if (a.degree != b.degree) return a.degree < b.degree;
  if (a.bins_per_axis != b.bins_per_axis) return a.bins_per_axis < b.bins_per_axis;
  return a.ridge_lambda > b.ridge_lambda;
}

}  // namespace

void HyperparameterGrid::validate() const {
  checkList(degrees, "degree");
  checkList(bins_per_axis, "bins per axis");
  checkList(ridge_lambdas, "ridge lambda");
  for (const int degree : degrees) {
    FitOptions fit;
    fit.degree = degree;
    fit.validate();
  }
  for (const int bins : bins_per_axis)
    DiscretiserParams{bins}.validate();
  for (const double lambda : ridge_lambdas) {
    FitOptions fit;
    fit.ridge_lambda = lambda;
    fit.validate();
  }
}

std::optional<std::size_t> chooseCandidate(const std::vector<HyperparameterCandidate>& candidates) {
  std::optional<double> top;
  for (const auto& c : candidates) {
    if (qualifies(c) && (!top || c.quality.r2 > *top)) top = c.quality.r2;
  }
  if (!top) return std::nullopt;
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto& c = candidates[i];
    if (!qualifies(c) || c.quality.r2 < *top - kValidationR2Tie) continue;
    if (!best || simpler(c, candidates[*best])) best = i;
  }
  return best;
}

std::vector<std::size_t> HyperparameterSearch::ranking() const {
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto key = [&](std::size_t i) {
    const auto& c = candidates[i];
    return !c.validated() ? 2 : (std::isnan(c.quality.r2) ? 1 : 0);
  };
  // By r² (exactly equal ones simpler first), undefined and failed ones after
  // in grid order; the tolerance of the choice is not an ordering, so the
  // chosen candidate is moved to the front instead.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const int ka = key(a);
    const int kb = key(b);
    if (ka != kb) return ka < kb;
    if (ka != 0) return false;
    const auto& ca = candidates[a];
    const auto& cb = candidates[b];
    if (ca.quality.r2 != cb.quality.r2) return ca.quality.r2 > cb.quality.r2;
    return simpler(ca, cb);
  });
  const auto it = std::find(order.begin(), order.end(), best);
  if (it != order.end()) std::rotate(order.begin(), it, it + 1);
  return order;
}

HyperparameterSearch searchHyperparameters(const SampleSet& samples,
                                           const std::vector<CoefficientId>& inputs,
                                           const HyperparameterGrid& grid, const FitOptions& base,
                                           const CrossValidationOptions& options) {
  grid.validate();
  base.validate();
  const FoldAssignment assignment = assignFolds(samples, options);
  HyperparameterSearch search;
  search.grid = grid;
  search.options = options;
  search.groups = assignment.groups;
  search.candidates.reserve(grid.size());
  for (const int degree : grid.degrees) {
    for (const int bins : grid.bins_per_axis) {
      for (const double lambda : grid.ridge_lambdas) {
        HyperparameterCandidate c;
        c.degree = degree;
        c.bins_per_axis = bins;
        c.ridge_lambda = lambda;
        FitOptions fit = base;
        fit.degree = degree;
        fit.ridge_lambda = lambda;
        try {
          const CrossValidation cv =
              crossValidate(samples, inputs, DiscretiserParams{bins}, fit, options, assignment);
          c.quality = cv.quality;
          c.outside_training_bounds = cv.outside_training_bounds;
        } catch (const InputError& e) {
          c.failure = e.what();
        }
        search.candidates.push_back(std::move(c));
      }
    }
  }
  const std::optional<std::size_t> best = chooseCandidate(search.candidates);
  if (!best) {
    const auto failed = std::find_if(search.candidates.begin(), search.candidates.end(),
                                     [](const auto& c) { return !c.validated(); });
    const std::string why = failed == search.candidates.end()
                                ? "r2 undefined: every sample has the same slip"
                                : "degree " + std::to_string(failed->degree) + ", " +
                                      std::to_string(failed->bins_per_axis) + " bins, ridge " +
                                      formatNumber(failed->ridge_lambda) + ": " + failed->failure;
    throw InputError("hyperparameter search: none of the " +
                     std::to_string(search.candidates.size()) + " candidates could be validated (" +
                     why + ")");
  }
  search.best = *best;
  return search;
}

SurfaceValidation surfaceValidation(const HyperparameterSearch& search) {
  const HyperparameterCandidate& c = search.chosen();
  SurfaceValidation v = surfaceValidation(search.options, c.quality, c.outside_training_bounds);
  v.candidates = static_cast<int>(search.candidates.size());
  v.degree_searched = search.grid.degrees.size() > 1;
  v.bins_searched = search.grid.bins_per_axis.size() > 1;
  v.ridge_searched = search.grid.ridge_lambdas.size() > 1;
  return v;
}

}  // namespace foothold
