// Synthetic slip samples for the learning and selection tests.
//
// Until the simulator writes real sample files, the tests draw samples from
// a known slip function: K uniformly in a box, slip = truth(K) + Gaussian
// noise, from one seeded generator. The first two samples sit on opposite
// corners of the box, so the training bounds of a fit are exactly the box and
// a polynomial given in scaled inputs u ∈ [−1, 1]^n has known coefficients.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <span>

#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold::testing {

/// The one seed of the synthetic data.
inline constexpr std::uint64_t kSyntheticSeed = 20100503;

/// Box the coefficients are drawn from [m, m, rad, m].
struct CoefficientBox {
  TerrainCoefficients lower{-0.04, 0.0, 2.0, 0.0};
  TerrainCoefficients upper{0.04, 0.08, 3.1, 0.05};
};

/// Maps a value of `input` in `box` to u ∈ [−1, 1].
inline double scaledInput(const CoefficientBox& box, CoefficientId input, double value) {
  const double lo = inputValue(box.lower, input);
  const double hi = inputValue(box.upper, input);
  return (value - 0.5 * (lo + hi)) / (0.5 * (hi - lo));
}

/// A polynomial given by its coefficients in scaled inputs, in the basis order
/// of PolynomialBasis(inputs.size(), degree).
struct ScaledPolynomial {
  std::vector<CoefficientId> inputs;
  PolynomialBasis basis;
  std::vector<double> coefficients;
  CoefficientBox box;

  [[nodiscard]] double operator()(const TerrainCoefficients& k) const {
    std::array<double, kCoefficientCount> u{};
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      u[i] = scaledInput(box, inputs[i], inputValue(k, inputs[i]));
    }
    return basis.combine(coefficients, std::span<const double>(u.data(), inputs.size()));
  }
};

/// slip = 0.30 + 0.10 u1 + 0.20 u2 − 0.05 u3 + degree-2 and degree-3 terms,
/// a smooth slip landscape in K1, K2, K3 of degree ≤ `degree`.
inline ScaledPolynomial knownSlipPolynomial(int degree = 3) {
  ScaledPolynomial p{{CoefficientId::kK1, CoefficientId::kK2, CoefficientId::kK3},
                     PolynomialBasis(3, degree),
                     {},
                     {}};
  const std::array<double, 20> all = {0.30,  0.10, 0.20,  -0.05,  0.04,  -0.03, 0.02,
                                      0.06,  0.01, -0.02, 0.015,  -0.01, 0.005, 0.02,
                                      -0.01, 0.03, 0.004, -0.006, 0.008, 0.01};
  p.coefficients.assign(all.begin(), all.begin() + p.basis.size());
  return p;
}

/// `count` samples with slip = truth(K) + N(0, noise²), K uniform in `box`,
/// the first two at the box's lower and upper corners.
inline SampleSet makeSyntheticSamples(
    int count, double noise, const std::function<double(const TerrainCoefficients&)>& truth,
    std::uint64_t seed = kSyntheticSeed, const CoefficientBox& box = {}) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gaussian(0.0, noise);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  SampleSet set;
  set.label_names = {"terrain", "seed"};
  for (int s = 0; s < count; ++s) {
    TerrainCoefficients k;
    if (s == 0) {
      k = box.lower;
    } else if (s == 1) {
      k = box.upper;
    } else {
      k = {between(box.lower.k1, box.upper.k1), between(box.lower.k2, box.upper.k2),
           between(box.lower.k3, box.upper.k3), between(box.lower.k4, box.upper.k4)};
    }
    const double slip = truth(k) + (noise > 0.0 ? gaussian(rng) : 0.0);
    set.samples.push_back({k, slip});
    set.labels.push_back("synthetic");
    set.labels.push_back(std::to_string(seed));
  }
  return set;
}

/// `trials` × `per_trial` samples drawn as makeSyntheticSamples draws them,
/// with the descriptive columns of a collected sample file's first two:
/// `trial` (0..trials−1, per_trial consecutive rows each) and `leg` (0..5).
inline SampleSet makeTrialSamples(int trials, int per_trial, double noise,
                                  const std::function<double(const TerrainCoefficients&)>& truth,
                                  std::uint64_t seed = kSyntheticSeed,
                                  const CoefficientBox& box = {}) {
  SampleSet set = makeSyntheticSamples(trials * per_trial, noise, truth, seed, box);
  set.label_names = {"trial", "leg"};
  set.labels.clear();
  for (int s = 0; s < trials * per_trial; ++s) {
    set.labels.push_back(std::to_string(s / per_trial));
    set.labels.push_back(std::to_string(s % 6));
  }
  return set;
}

}  // namespace foothold::testing
