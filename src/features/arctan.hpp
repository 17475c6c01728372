// A branch-free arctan for the descriptors' slope, on doubles or on vectors.
//
// glibc's atan is a call per value: on a whole map it took a fifth of the
// descriptors' time, one cell at a time between the vectorised kernels.
// This version takes Cephes' atan (range reduction at tan(3π/8) and 0.66, a
// rational function of degree 4/5 on the reduced argument) for arguments
// ≥ 0, written with selects so that it runs on the kernels' GCC vectors as on
// a double, with the same operations per value. Accuracy: within 1 ulp of
// the exact arctan (tested; 0.94 ulp measured, glibc's atan 0.51), so 5 % of
// arguments differ from glibc's by 1 ulp; +∞ gives π/2 and NaN gives NaN.
// The module is built with -ffp-contract=off, so the result is the same on
// every instruction set. Private to the features module.
#pragma once

namespace foothold::features_detail {

// Always inlined into its caller, so GCC's note on passing 32- and 64-byte
// vectors between functions compiled for different instruction sets does
// not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

/// arctan(x) [rad] for x ≥ 0 (or +∞, NaN): a double, or a GCC vector of
/// doubles lane by lane.
template <class V>
[[gnu::always_inline]] inline V arctanNonNegative(V x) noexcept {
  constexpr double p0 = -8.750608600031904122785e-1, p1 = -1.615753718733365076637e1,
                   p2 = -7.500855792314704667340e1, p3 = -1.228866684490136173410e2,
                   p4 = -6.485021904942025371773e1;
  constexpr double q0 = 2.485846490142306297962e1, q1 = 1.650270098316988542046e2,
                   q2 = 4.328810604912902668951e2, q3 = 4.853903996359136964868e2,
                   q4 = 1.945506571482613964425e2;
  constexpr double kTan3PiOver8 = 2.41421356237309504880;
  constexpr double kReducedFrom = 0.66;
  // π/2 and π/4 as doubles, and the rounding remainder of π/2.
  constexpr double kHalfPi = 1.57079632679489661923, kQuarterPi = 0.78539816339744830962;
  constexpr double kHalfPiLo = 6.123233995736765886130e-17;
  const V zero = V{} + 0.0;
  // atan(x) = π/2 + atan(−1/x) beyond tan(3π/8), π/4 + atan((x − 1)/(x + 1))
  // beyond 0.66: the reduced argument is one quotient (x/1 = x exactly).
  const V one = zero + 1.0;
  const V numerator = x > kTan3PiOver8 ? zero - 1.0 : (x > kReducedFrom ? x - 1.0 : x);
  const V denominator = x > kTan3PiOver8 ? x : (x > kReducedFrom ? x + 1.0 : one);
  const V t = numerator / denominator;
  const V base = x > kTan3PiOver8 ? zero + kHalfPi : (x > kReducedFrom ? zero + kQuarterPi : zero);
  const V low =
      x > kTan3PiOver8 ? zero + kHalfPiLo : (x > kReducedFrom ? zero + 0.5 * kHalfPiLo : zero);
  const V z = t * t;
  const V p = (((p0 * z + p1) * z + p2) * z + p3) * z + p4;
  const V q = ((((z + q0) * z + q1) * z + q2) * z + q3) * z + q4;
  return base + ((t * (z * p / q) + t) + low);
}

#pragma GCC diagnostic pop

}  // namespace foothold::features_detail
