// Leg numbering of a hexapod: the one order every foothold module uses.
//
// Legs are numbered 0..5 as LF, LM, LR, RF, RM, RR (left front, left middle,
// left rear, then the right side in the same order), so leg l and leg l + 3
// are mirror images of each other in the trunk's x–z plane. The tripod gait
// moves the two groups {LF, RM, LR} and {RF, LM, RR} alternately; they are
// exposed here as data so that a gait is a table, not a branch. The trunk
// frame is x forward, y left, z up, so left legs sit at y > 0.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace foothold {

/// Number of legs of a hexapod.
inline constexpr int kLegCount = 6;

/// Leg indices, in the order used by every per-leg array.
enum LegIndex : int {
  kLegLF = 0,  ///< left front
  kLegLM = 1,  ///< left middle
  kLegLR = 2,  ///< left rear
  kLegRF = 3,  ///< right front
  kLegRM = 4,  ///< right middle
  kLegRR = 5,  ///< right rear
};

/// The two tripods of the tripod gait: each is statically stable on its own.
inline constexpr std::array<std::array<int, 3>, 2> kTripodGroups = {{
    {kLegLF, kLegRM, kLegLR},
    {kLegRF, kLegLM, kLegRR},
}};

/// True for leg indices 0..5.
[[nodiscard]] constexpr bool isValidLeg(int leg) noexcept {
  return leg >= 0 && leg < kLegCount;
}

/// True for LF, LM, LR (the legs at y > 0). Precondition: isValidLeg(leg).
[[nodiscard]] constexpr bool isLeftLeg(int leg) noexcept {
  return leg < 3;
}

/// +1 for a left leg, −1 for a right leg: the factor that mirrors y and yaw.
[[nodiscard]] constexpr double sideSign(int leg) noexcept {
  return isLeftLeg(leg) ? 1.0 : -1.0;
}

/// The leg on the other side at the same position (LF ↔ RF, ...).
[[nodiscard]] constexpr int mirrorLeg(int leg) noexcept {
  return (leg + 3) % kLegCount;
}

/// Index 0 or 1 of the tripod group the leg belongs to.
[[nodiscard]] constexpr int tripodGroupOf(int leg) noexcept {
  for (int g = 0; g < 2; ++g) {
    for (int member : kTripodGroups[static_cast<std::size_t>(g)]) {
      if (member == leg) return g;
    }
  }
  return -1;
}

/// "LF", "LM", "LR", "RF", "RM", "RR"; "?" for an invalid index.
[[nodiscard]] std::string_view legName(int leg) noexcept;

/// Inverse of legName (exact, upper case); nullopt for anything else.
[[nodiscard]] std::optional<int> legFromName(std::string_view name) noexcept;

/// Throws InputError naming `leg` unless isValidLeg(leg).
void requireValidLeg(int leg);

}  // namespace foothold
