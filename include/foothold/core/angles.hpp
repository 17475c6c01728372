// Degrees and radians.
//
// foothold computes in radians (SI) and speaks degrees where people read or
// write angles: config files, reports and command-line options. These are
// the one conversion used everywhere: the two constants scale values, the
// two functions convert one angle.
#pragma once

#include <numbers>

namespace foothold {

/// Radians in one degree: multiply degrees by it.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
/// Degrees in one radian: multiply radians by it.
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

/// An angle in degrees, converted to radians.
[[nodiscard]] constexpr double radiansFromDegrees(double degrees) noexcept {
  return degrees * std::numbers::pi / 180.0;
}

/// An angle in radians, converted to degrees.
[[nodiscard]] constexpr double degreesFromRadians(double radians) noexcept {
  return radians * 180.0 / std::numbers::pi;
}

}  // namespace foothold
