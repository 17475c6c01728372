// Discretisation of a slip point cloud into bin means (Belter et al. 2010, §V-B, Fig. 4).
//
// Raw samples are ambiguous: feet put on cells with the same coefficients
// slip by different amounts. The discretiser lays a regular grid over the
// chosen inputs — the box spanned by the samples, split into the same number
// of bins along every axis — and turns each non-empty bin into one point at
// the bin's centre carrying the mean slip of its samples and their count.
// The polynomial is fitted to these points (decision_surface.hpp).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "foothold/learning/coefficient_id.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold {

/// Parameters of the discretiser.
struct DiscretiserParams {
  /// Bins along each input axis (1..10000); default 10.
  int bins_per_axis = 10;

  /// InputError naming the value when out of range.
  void validate() const;
};

/// The points a decision surface is fitted to (the paper's p_f).
struct TrainingPoints {
  std::vector<CoefficientId> inputs;  ///< variables, in polynomial order
  Eigen::MatrixXd x;                  ///< one point per row, one input per column
  Eigen::VectorXd slip;               ///< mean slip of each point [-]
  std::vector<int> counts;            ///< samples behind each point
  /// Training bounds per input: the smallest and largest sample value
  /// [m or rad]. Cells outside them are "unknown" to the surface.
  Eigen::VectorXd lower, upper;
  int bins_per_axis = 0;         ///< 0 when the points are raw samples
  std::size_t sample_count = 0;  ///< samples used

  [[nodiscard]] Eigen::Index size() const noexcept { return x.rows(); }
};

/// Bins `samples` over `inputs`. Bin b of an input spans
/// [lower + b·w, lower + (b+1)·w), w = (upper − lower)/bins; the largest
/// sample falls into the last bin; an input with a single value has one
/// zero-width bin at that value. Points come in increasing bin order (first
/// input slowest). InputError on no samples, no or repeated inputs, or a
/// non-finite value in an input or in slip.
[[nodiscard]] TrainingPoints discretiseSamples(const SampleSet& samples,
                                               const std::vector<CoefficientId>& inputs,
                                               const DiscretiserParams& params = {});

/// One point per sample, without binning (count 1, bins_per_axis 0); same
/// bounds and checks as discretiseSamples.
[[nodiscard]] TrainingPoints trainingPointsFromSamples(const SampleSet& samples,
                                                       const std::vector<CoefficientId>& inputs);

}  // namespace foothold
