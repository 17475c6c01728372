#include "foothold/learning/discretiser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr int kMaxBinsPerAxis = 10000;

void checkInputs(const std::vector<CoefficientId>& inputs) {
  if (inputs.empty()) throw InputError("no terrain inputs chosen (expected e.g. K1,K2,K3)");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (inputs[i] == inputs[j]) {
        throw InputError("terrain input " + std::string(inputName(inputs[i])) + " is chosen twice");
      }
    }
  }
}

// Inputs, bounds and finiteness checks shared by both ways of making points.
TrainingPoints startPoints(const SampleSet& samples, const std::vector<CoefficientId>& inputs) {
  checkInputs(inputs);
  if (samples.samples.empty()) throw InputError("no samples to learn from");
  const auto d = static_cast<Eigen::Index>(inputs.size());
  TrainingPoints points;
  points.inputs = inputs;
  points.lower = Eigen::VectorXd::Constant(d, std::numeric_limits<double>::infinity());
  points.upper = Eigen::VectorXd::Constant(d, -std::numeric_limits<double>::infinity());
  for (std::size_t s = 0; s < samples.samples.size(); ++s) {
    const Sample& sample = samples.samples[s];
    if (!std::isfinite(sample.slip)) {
      throw InputError("sample " + std::to_string(s) + ": slip is not finite");
    }
    for (Eigen::Index i = 0; i < d; ++i) {
      const double v = inputValue(sample.k, inputs[static_cast<std::size_t>(i)]);
      if (!std::isfinite(v)) {
        throw InputError("sample " + std::to_string(s) + ": input " +
                         std::string(inputName(inputs[static_cast<std::size_t>(i)])) +
                         " is not finite");
      }
      points.lower[i] = std::min(points.lower[i], v);
      points.upper[i] = std::max(points.upper[i], v);
    }
  }
  points.sample_count = samples.samples.size();
  return points;
}

}  // namespace

void DiscretiserParams::validate() const {
  if (bins_per_axis < 1 || bins_per_axis > kMaxBinsPerAxis) {
    throw InputError("bins_per_axis = " + std::to_string(bins_per_axis) + " is out of range (1.." +
                     std::to_string(kMaxBinsPerAxis) + ")");
  }
}

TrainingPoints discretiseSamples(const SampleSet& samples, const std::vector<CoefficientId>& inputs,
                                 const DiscretiserParams& params) {
  params.validate();
  TrainingPoints points = startPoints(samples, inputs);
  const auto d = static_cast<Eigen::Index>(inputs.size());
  const int bins = params.bins_per_axis;
  points.bins_per_axis = bins;
  const Eigen::VectorXd width = (points.upper - points.lower) / bins;

  // Each sample's bin as one integer (first input most significant), so that
  // sorting groups a bin's samples and orders the bins.
  std::vector<std::pair<std::uint64_t, double>> keyed;
  keyed.reserve(samples.samples.size());
  for (const Sample& sample : samples.samples) {
    std::uint64_t key = 0;
    for (Eigen::Index i = 0; i < d; ++i) {
      const double v = inputValue(sample.k, inputs[static_cast<std::size_t>(i)]);
      int b = 0;
      if (width[i] > 0.0) {
        b = std::clamp(static_cast<int>(std::floor((v - points.lower[i]) / width[i])), 0, bins - 1);
      }
      key = key * static_cast<std::uint64_t>(bins) + static_cast<std::uint64_t>(b);
    }
    keyed.emplace_back(key, sample.slip);
  }
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  std::vector<std::uint64_t> bin_keys;
  std::vector<double> sums;
  for (const auto& [key, slip] : keyed) {
    if (bin_keys.empty() || bin_keys.back() != key) {
      bin_keys.push_back(key);
      sums.push_back(0.0);
      points.counts.push_back(0);
    }
    sums.back() += slip;
    ++points.counts.back();
  }

  const auto n = static_cast<Eigen::Index>(bin_keys.size());
  points.x.resize(n, d);
  points.slip.resize(n);
  for (Eigen::Index p = 0; p < n; ++p) {
    std::uint64_t key = bin_keys[static_cast<std::size_t>(p)];
    for (Eigen::Index i = d - 1; i >= 0; --i) {
      const auto b = static_cast<double>(key % static_cast<std::uint64_t>(bins));
      key /= static_cast<std::uint64_t>(bins);
      points.x(p, i) = points.lower[i] + (b + 0.5) * width[i];
    }
    points.slip[p] = sums[static_cast<std::size_t>(p)] / points.counts[static_cast<std::size_t>(p)];
  }
  return points;
}

TrainingPoints trainingPointsFromSamples(const SampleSet& samples,
                                         const std::vector<CoefficientId>& inputs) {
  TrainingPoints points = startPoints(samples, inputs);
  const auto n = static_cast<Eigen::Index>(samples.samples.size());
  const auto d = static_cast<Eigen::Index>(inputs.size());
  points.x.resize(n, d);
  points.slip.resize(n);
  points.counts.assign(static_cast<std::size_t>(n), 1);
  for (Eigen::Index p = 0; p < n; ++p) {
    const Sample& sample = samples.samples[static_cast<std::size_t>(p)];
    for (Eigen::Index i = 0; i < d; ++i) {
      points.x(p, i) = inputValue(sample.k, inputs[static_cast<std::size_t>(i)]);
    }
    points.slip[p] = sample.slip;
  }
  return points;
}

}  // namespace foothold
