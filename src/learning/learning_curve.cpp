#include "foothold/learning/learning_curve.hpp"

#include "foothold/core/error.hpp"

namespace foothold {

std::vector<std::size_t> learningCurveSizes(std::size_t groups, int folds) {
  std::vector<std::size_t> sizes;
  if (folds < 1 || groups < static_cast<std::size_t>(folds)) return sizes;
  for (auto n = static_cast<std::size_t>(folds); n < groups; n *= 2)
    sizes.push_back(n);
  sizes.push_back(groups);
  return sizes;
}

std::vector<LearningCurvePoint> learningCurve(const SampleSet& samples,
                                              const std::vector<CoefficientId>& inputs,
                                              const DiscretiserParams& bins, const FitOptions& fit,
                                              const CrossValidationOptions& cv,
                                              const std::vector<std::size_t>& sizes) {
  cv.validate();
  bins.validate();
  fit.validate();
  std::vector<LearningCurvePoint> curve;
  curve.reserve(sizes.size());
  for (const std::size_t size : sizes) {
    const SampleSet draw = drawGroups(samples, cv.group_by, size, cv.seed);
    LearningCurvePoint point;
    point.groups = size;
    point.samples = draw.size();
    try {
      point.quality = crossValidate(draw, inputs, bins, fit, cv).quality;
    } catch (const InputError& e) {
      point.error = e.what();
    }
    curve.push_back(std::move(point));
  }
  return curve;
}

}  // namespace foothold
