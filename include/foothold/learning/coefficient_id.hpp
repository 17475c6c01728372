// Which terrain coefficients a decision surface reads.
//
// A decision surface is a polynomial in a chosen subset of K1..K4 (the paper
// uses K1, K2 or K1, K2, K3; any non-empty subset works). CoefficientId names
// one coefficient; the functions here turn "K1,K2,K3" into a list, back into
// text, and pick the chosen values out of a TerrainCoefficients.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/features/terrain_coefficients.hpp"

namespace foothold {

/// One of the four terrain coefficients (features/terrain_coefficients.hpp).
enum class CoefficientId : int { kK1 = 0, kK2 = 1, kK3 = 2, kK4 = 3 };

/// Largest number of inputs a surface can have (K1..K4).
inline constexpr int kCoefficientCount = 4;

/// "K1".."K4".
[[nodiscard]] std::string_view inputName(CoefficientId input) noexcept;

/// Parses "K1".."K4" (case-insensitive); InputError naming `text` otherwise.
[[nodiscard]] CoefficientId parseInput(std::string_view text);

/// Parses a comma-separated list such as "K1,K2,K3". InputError on an empty
/// list, an unknown name or a repeated input. Order is kept: it fixes the
/// order of the polynomial's variables.
[[nodiscard]] std::vector<CoefficientId> parseInputList(std::string_view text);

/// "K1,K2,K3".
[[nodiscard]] std::string formatInputList(const std::vector<CoefficientId>& inputs);

/// The coefficients as an array indexed by CoefficientId.
[[nodiscard]] inline std::array<double, kCoefficientCount> asArray(
    const TerrainCoefficients& k) noexcept {
  return {k.k1, k.k2, k.k3, k.k4};
}

/// Value of `input` in `k` [m or rad].
[[nodiscard]] inline double inputValue(const TerrainCoefficients& k, CoefficientId input) noexcept {
  switch (input) {
    case CoefficientId::kK1:
      return k.k1;
    case CoefficientId::kK2:
      return k.k2;
    case CoefficientId::kK3:
      return k.k3;
    case CoefficientId::kK4:
      return k.k4;
  }
  return k.k1;
}

}  // namespace foothold
