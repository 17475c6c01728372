// Private to the terrain module: random numbers that are the same on every
// standard library. std::uniform_real_distribution's algorithm is not fixed
// by the standard, so a seed would give other terrain elsewhere.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>

namespace foothold::portable_random {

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

/// Uniform integer in [low, high] (both included), by the same portable route.
inline int uniformInt(std::mt19937_64& rng, int low, int high) {
  const double span = static_cast<double>(high) - low + 1.0;
  return std::min(high, low + static_cast<int>(uniform01(rng) * span));
}

}  // namespace foothold::portable_random
