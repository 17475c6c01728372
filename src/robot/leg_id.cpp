#include "foothold/robot/leg_id.hpp"

#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr std::array<std::string_view, kLegCount> kLegNames = {"LF", "LM", "LR", "RF", "RM", "RR"};

}  // namespace

std::string_view legName(int leg) noexcept {
  return isValidLeg(leg) ? kLegNames[static_cast<std::size_t>(leg)] : std::string_view("?");
}

std::optional<int> legFromName(std::string_view name) noexcept {
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (kLegNames[static_cast<std::size_t>(leg)] == name) return leg;
  }
  return std::nullopt;
}

void requireValidLeg(int leg) {
  if (!isValidLeg(leg)) {
    throw InputError("leg index " + std::to_string(leg) + " is out of range (0..5 = LF..RR)");
  }
}

}  // namespace foothold
