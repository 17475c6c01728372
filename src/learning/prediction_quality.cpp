#include "foothold/learning/prediction_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace foothold {
namespace {

void checkSizes(std::span<const double> a, std::span<const double> b, const char* what) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(a.size()) +
                                " predictions but " + std::to_string(b.size()) + " observations");
  }
}

double mean(std::span<const double> v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

std::vector<double> averageRanks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first + 1;
    while (last < order.size() && values[order[last]] == values[order[first]])
      ++last;
    // Positions first..last−1 hold equal values: ranks first+1..last, averaged.
    const double rank = 0.5 * static_cast<double>(first + 1 + last);
    for (std::size_t i = first; i < last; ++i)
      ranks[order[i]] = rank;
    first = last;
  }
  return ranks;
}

double spearmanCorrelation(std::span<const double> a, std::span<const double> b) {
  checkSizes(a, b, "spearmanCorrelation");
  if (a.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> ra = averageRanks(a);
  const std::vector<double> rb = averageRanks(b);
  const double ma = mean(ra);
  const double mb = mean(rb);
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    const double da = ra[i] - ma;
    const double db = rb[i] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (saa == 0.0 || sbb == 0.0) return std::numeric_limits<double>::quiet_NaN();
  // Rounding may carry |ρ| a hair past 1 for perfectly (anti-)monotone data.
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

PredictionQuality predictionQuality(std::span<const double> predicted,
                                    std::span<const double> observed) {
  checkSizes(predicted, observed, "predictionQuality");
  if (observed.empty()) throw std::invalid_argument("predictionQuality: no pairs");
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (!std::isfinite(predicted[i]) || !std::isfinite(observed[i])) {
      throw std::invalid_argument("predictionQuality: pair " + std::to_string(i) +
                                  " is not finite");
    }
  }
  const double observed_mean = mean(observed);
  double sse = 0.0;
  double sst = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const double r = predicted[i] - observed[i];
    const double d = observed[i] - observed_mean;
    sse += r * r;
    sst += d * d;
  }
  PredictionQuality q;
  q.n = observed.size();
  q.rmse = std::sqrt(sse / static_cast<double>(q.n));
  q.r2 = sst > 0.0 ? 1.0 - sse / sst : std::numeric_limits<double>::quiet_NaN();
  q.spearman = spearmanCorrelation(predicted, observed);
  return q;
}

}  // namespace foothold
