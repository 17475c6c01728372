// How much of a measurement its group shares: the one-way random-effects
// decomposition of a value's variance into a part common to its group and a
// part of its own.
//
// The stances of one step of a tripod gait slip largely together, because
// the trunk's motion moves all three feet. A model that predicts one
// stance's slip from the terrain under that foot can explain the common part
// only through what the step's terrain decides, so the shared fraction tells
// how far a held-out r² can rise with per-foothold inputs (docs/learning.md,
// "Why the held-out r² stays low"). The estimator is the intraclass
// correlation ICC(1) of the one-way analysis of variance (Shrout & Fleiss
// 1979), with the average group size of unbalanced designs.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

namespace foothold {

/// The part of the variance of values that their groups have in common.
struct SharedVariance {
  /// ICC(1) = (MSB − MSW) / (MSB + (n₀ − 1)·MSW), MSB and MSW the mean
  /// squares between and within groups, n₀ the average group size
  /// (N − Σnᵢ²/N)/(G − 1): the estimated fraction of the variance common to
  /// a group; 1 when members agree exactly, near 0 (it can be negative) when
  /// groups do not matter. NaN when it is undefined (fewer than two groups,
  /// or every value equal).
  double intraclass_correlation = std::numeric_limits<double>::quiet_NaN();
  /// Pearson's correlation of each value with the mean of the other members
  /// of its group: how well the rest of the group predicts one member. NaN
  /// when either side is constant.
  double others_correlation = std::numeric_limits<double>::quiet_NaN();
  std::size_t groups = 0;   ///< groups with at least two members (the others are left out)
  std::size_t samples = 0;  ///< values in those groups
};

/// The shared variance of `values`, value i in group `group_ids[i]` (any
/// numbering). Groups of one value carry no within-group information and are
/// left out. std::invalid_argument when the sizes differ or a value is not
/// finite.
[[nodiscard]] SharedVariance sharedVariance(std::span<const double> values,
                                            std::span<const std::size_t> group_ids);

}  // namespace foothold
