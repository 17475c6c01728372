// Degrees and radians.
//
// foothold computes in radians (SI) and speaks degrees where people read or
// write angles: config files, reports and command-line options. These are
// the one conversion used everywhere.
#pragma once

#include <numbers>

namespace foothold {

/// Radians in one degree.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

/// An angle in degrees, converted to radians.
[[nodiscard]] constexpr double radiansFromDegrees(double degrees) noexcept {
  return degrees * kRadiansPerDegree;
}

/// An angle in radians, converted to degrees.
[[nodiscard]] constexpr double degreesFromRadians(double radians) noexcept {
  return radians / kRadiansPerDegree;
}

}  // namespace foothold
