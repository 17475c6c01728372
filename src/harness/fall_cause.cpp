#include "foothold/harness/fall_cause.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "foothold/core/angles.hpp"

namespace foothold {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

}  // namespace

std::string_view toString(FallCauseKind kind) noexcept {
  switch (kind) {
    case FallCauseKind::kNone:
      return "none";
    case FallCauseKind::kFootInGap:
      return "foot_in_gap";
    case FallCauseKind::kLegOutOfReach:
      return "leg_out_of_reach";
    case FallCauseKind::kTipOver:
      return "tip_over";
    case FallCauseKind::kTrunkContact:
      return "trunk_contact";
  }
  return "?";
}

FallCause classifyFall(const FallEvidence& e, const FallRules& rules) {
  FallCause cause;
  if (!isFall(e.status)) return cause;
  cause.time = e.time;

  int deepest = -1;
  for (int l = 0; l < kLegCount; ++l) {
    const double drop = e.foot_drop[static_cast<std::size_t>(l)];
    if (std::isfinite(drop) && drop > rules.foot_drop_threshold &&
        (deepest < 0 || drop > e.foot_drop[static_cast<std::size_t>(deepest)])) {
      deepest = l;
    }
  }
  if (deepest >= 0) {
    cause.kind = FallCauseKind::kFootInGap;
    cause.body_part = "foot";
    cause.leg = deepest;
    cause.detail = "foot " + std::string(legName(deepest)) +
                   format(" %.1f cm below its foothold",
                          100.0 * e.foot_drop[static_cast<std::size_t>(deepest)]);
    return cause;
  }

  int latest = -1;
  for (int l = 0; l < kLegCount; ++l) {
    const double t = e.last_out_of_reach[static_cast<std::size_t>(l)];
    if (std::isfinite(t) && e.time - t <= rules.reach_window &&
        (latest < 0 || t > e.last_out_of_reach[static_cast<std::size_t>(latest)])) {
      latest = l;
    }
  }
  if (latest >= 0) {
    cause.kind = FallCauseKind::kLegOutOfReach;
    cause.body_part = "leg";
    cause.leg = latest;
    cause.detail = "leg " + std::string(legName(latest)) +
                   format(" out of reach %.2f s before the fall",
                          e.time - e.last_out_of_reach[static_cast<std::size_t>(latest)]);
    return cause;
  }

  cause.body_part = "trunk";
  if (e.status == SimulationStatus::kFellTilt) {
    cause.kind = FallCauseKind::kTipOver;
    cause.detail = format("roll %.1f deg, pitch %.1f deg", e.roll * kDegreesPerRadian,
                          e.pitch * kDegreesPerRadian);
    return cause;
  }
  cause.kind = FallCauseKind::kTrunkContact;
  const Eigen::Vector3d& p = e.lowest_underside_point;
  cause.detail = p.allFinite() ? format("underside touched the terrain at (%.3f, %.3f, %.3f) m",
                                        p.x(), p.y(), p.z())
                               : std::string("underside touched the terrain");
  return cause;
}

}  // namespace foothold
