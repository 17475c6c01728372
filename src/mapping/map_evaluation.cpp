#include "foothold/mapping/map_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSameGeometry(const GridGeometry& a, const GridGeometry& b, const char* what) {
  if (!a.sameAs(b))
    throw InputError(std::string("map evaluation: ") + what + " differ in geometry");
}

}  // namespace

MapErrorStats compareWithTruth(const HeightGrid& map, const HeightGrid& truth,
                               const Grid<std::uint8_t>* mask) {
  requireSameGeometry(map.geometry(), truth.geometry(), "map and truth");
  if (mask != nullptr) requireSameGeometry(map.geometry(), mask->geometry(), "map and mask");
  std::vector<double> errors;
  double sum = 0.0;
  double sum_squares = 0.0;
  const auto m = map.values();
  const auto t = truth.values();
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (std::isnan(m[k]) || std::isnan(t[k])) continue;
    if (mask != nullptr && mask->values()[k] == 0) continue;
    const double e = m[k] - t[k];
    sum += e;
    sum_squares += e * e;
    errors.push_back(std::abs(e));
  }
  MapErrorStats stats;
  stats.compared_cells = errors.size();
  if (errors.empty()) {
    stats.rms_error = stats.max_error = stats.p95_error = stats.mean_error = kNaN;
    return stats;
  }
  const double n = static_cast<double>(errors.size());
  stats.rms_error = std::sqrt(sum_squares / n);
  stats.mean_error = sum / n;
  stats.max_error = *std::max_element(errors.begin(), errors.end());
  // Nearest-rank percentile: the smallest error not exceeded by 95 % of cells.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * n)) - 1;
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(rank),
                   errors.end());
  stats.p95_error = errors[rank];
  return stats;
}

double knownFraction(const HeightGrid& map, const Grid<std::uint8_t>& mask) {
  requireSameGeometry(map.geometry(), mask.geometry(), "map and mask");
  std::size_t in_mask = 0;
  std::size_t known = 0;
  const auto m = map.values();
  const auto k = mask.values();
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (k[i] == 0) continue;
    ++in_mask;
    if (!std::isnan(m[i])) ++known;
  }
  return in_mask == 0 ? kNaN : static_cast<double>(known) / static_cast<double>(in_mask);
}

}  // namespace foothold
