#include "foothold/learning/shared_variance.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace foothold {

SharedVariance sharedVariance(std::span<const double> values,
                              std::span<const std::size_t> group_ids) {
  if (values.size() != group_ids.size()) {
    throw std::invalid_argument("sharedVariance: " + std::to_string(values.size()) +
                                " values but " + std::to_string(group_ids.size()) + " group ids");
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("sharedVariance: a value is not finite");
  }
  // The members of each group, contiguous: indices sorted by group id, ties
  // in input order so the sums do not depend on the sort.
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return group_ids[a] < group_ids[b]; });
  struct Group {
    std::size_t begin, end;
    double mean;
  };
  std::vector<Group> groups;
  SharedVariance out;
  double total = 0.0;
  for (std::size_t b = 0; b < order.size();) {
    std::size_t e = b + 1;
    while (e < order.size() && group_ids[order[e]] == group_ids[order[b]])
      ++e;
    if (e - b >= 2) {
      double sum = 0.0;
      for (std::size_t i = b; i < e; ++i)
        sum += values[order[i]];
      groups.push_back({b, e, sum / static_cast<double>(e - b)});
      total += sum;
      out.samples += e - b;
    }
    b = e;
  }
  out.groups = groups.size();
  if (out.groups < 2) return out;
  const auto n_total = static_cast<double>(out.samples);
  const auto g_total = static_cast<double>(out.groups);
  const double grand_mean = total / n_total;
  double between = 0.0, within = 0.0, sizes_squared = 0.0;
  // Each value against the mean of the other members of its group, in two
  // passes (means first) so the correlation does not lose digits.
  std::vector<double> others(out.samples);
  std::size_t k = 0;
  double others_total = 0.0;
  for (const Group& g : groups) {
    const auto size = static_cast<double>(g.end - g.begin);
    between += size * (g.mean - grand_mean) * (g.mean - grand_mean);
    sizes_squared += size * size;
    for (std::size_t i = g.begin; i < g.end; ++i, ++k) {
      const double x = values[order[i]];
      within += (x - g.mean) * (x - g.mean);
      others[k] = (g.mean * size - x) / (size - 1.0);
      others_total += others[k];
    }
  }
  const double msb = between / (g_total - 1.0);
  const double msw = within / (n_total - g_total);
  const double n0 = (n_total - sizes_squared / n_total) / (g_total - 1.0);
  const double denominator = msb + (n0 - 1.0) * msw;
  if (denominator > 0.0) out.intraclass_correlation = (msb - msw) / denominator;

  const double others_mean = others_total / n_total;
  double cov = 0.0, var_x = 0.0, var_y = 0.0;
  k = 0;
  for (const Group& g : groups) {
    for (std::size_t i = g.begin; i < g.end; ++i, ++k) {
      const double dx = values[order[i]] - grand_mean;
      const double dy = others[k] - others_mean;
      cov += dx * dy;
      var_x += dx * dx;
      var_y += dy * dy;
    }
  }
  if (var_x > 0.0 && var_y > 0.0) out.others_correlation = cov / std::sqrt(var_x * var_y);
  return out;
}

}  // namespace foothold
