// A branch-free arccos for the per-cell K3 loop.
//
// glibc's acos is accurate but branchy: 3–6 ns per call in isolation on this
// project's machine, and in a whole-map loop that calls it (terrain
// data, so the range branches mispredict) it took ~60 % of the time and kept
// the loop from being vectorised. This version uses the classic split (asin
// polynomial for |x| ≤ 1/2, half-angle identity beyond) with one polynomial
// for both halves, written with selects the compiler turns into blends in
// the vectorised loops. Accuracy: within 2 ulp of the exact arccos on
// [−1, 1] (tested; 1.2 ulp measured); NaN in, NaN out.
// Private to the features module.
#pragma once

#include <cmath>

namespace foothold::features_detail {

/// arccos(x) [rad] for x in [−1, 1]; NaN for NaN or |x| > 1.
[[nodiscard]] inline double arccos(double x) noexcept {
  // g(z) = (asin(√z) − √z) / z^(3/2) on z ∈ [0, 1/4]: degree-12 Chebyshev
  // interpolant (fitted in 60-digit arithmetic; relative error 1.2e-16).
  constexpr double c0 = 0.16666666666666669, c1 = 0.07499999999998433, c2 = 0.04464285714635543,
                   c3 = 0.030381944138531247, c4 = 0.02237217294214989, c5 = 0.017352392720869973,
                   c6 = 0.013971212973552933, c7 = 0.011479177415184906, c8 = 0.01032281435018578,
                   c9 = 0.005457506718640358, c10 = 0.01740087944269402,
                   c11 = -0.014851887071247204, c12 = 0.028757851367421566;
  // π and π/2 as a double plus the rounding remainder.
  constexpr double kPiHi = 3.141592653589793116, kPiLo = 1.2246467991473532e-16;
  constexpr double kHalfPiHi = 1.5707963267948966192, kHalfPiLo = 6.123233995736766e-17;

  const double ax = std::abs(x);
  const bool central = ax <= 0.5;
  // For |x| > 1/2, acos(|x|) = 2·asin(√w) with w = (1 − |x|)/2 (exact here).
  const double w = 0.5 - 0.5 * ax;
  const double z = central ? x * x : w;
  const double root_w = std::sqrt(w);  // unconditional: w ≥ 0 on [−1, 1], and no branch
  const double t = central ? x : root_w;
  // Estrin's scheme: shorter dependency chain than Horner.
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p01 = c0 + c1 * z, p23 = c2 + c3 * z, p45 = c4 + c5 * z, p67 = c6 + c7 * z,
               p89 = c8 + c9 * z, p1011 = c10 + c11 * z;
  const double p03 = p01 + p23 * z2, p47 = p45 + p67 * z2, p811 = p89 + p1011 * z2;
  const double g = (p03 + p47 * z4) + (p811 + c12 * z4) * z8;
  const double asin_t = t + t * (z * g);
  const double central_result = kHalfPiHi - (asin_t - kHalfPiLo);
  const double outer_result = x > 0.0 ? 2.0 * asin_t : kPiHi - (2.0 * asin_t - kPiLo);
  return central ? central_result : outer_result;
}

}  // namespace foothold::features_detail
