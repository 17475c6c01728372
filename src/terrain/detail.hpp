// Helpers private to the terrain module: portable random numbers and the
// number format of error messages.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace foothold::terrain_detail {

/// Uniform in [0, 1) from the top 53 bits of one mt19937_64 draw. Used instead
/// of std::uniform_real_distribution, whose algorithm differs between standard
/// libraries, so that a seed gives the same terrain everywhere.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in [low, high).
inline double uniform(std::mt19937_64& rng, double low, double high) {
  return low + (high - low) * uniform01(rng);
}

/// Shortest decimal form that reads back as `value`, so an error message shows
/// what the user typed.
inline std::string formatNumber(double value) {
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace foothold::terrain_detail
