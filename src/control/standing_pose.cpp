#include "foothold/control/standing_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "foothold/control/trunk_clearance.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"

namespace foothold {

StandingPose standingPose(const HexapodModel& model, const TerrainHeightFunction& height,
                          const Eigen::Vector2d& xy, double yaw, double trunk_height, double drop) {
  if (!xy.allFinite() || !std::isfinite(yaw) || !std::isfinite(trunk_height) ||
      !std::isfinite(drop)) {
    throw InputError("start pose: position, yaw, trunk height and drop must be finite");
  }
  StandingPose pose;
  const Eigen::Matrix3d heading = rotationFromRollPitchYaw(0.0, 0.0, yaw);
  double mean_z = 0.0;
  for (int l = 0; l < kLegCount; ++l) {
    const Eigen::Vector3d nominal = model.nominalFootInTrunk(l, trunk_height);
    const Eigen::Vector2d foot_xy = xy + (heading * nominal).head<2>();
    const double z = height(foot_xy);
    if (!std::isfinite(z)) {
      throw InputError("start pose: no terrain under leg " + std::string(legName(l)) + " at (" +
                       std::to_string(foot_xy.x()) + ", " + std::to_string(foot_xy.y()) + ")");
    }
    pose.footholds[static_cast<std::size_t>(l)] = Eigen::Vector3d(foot_xy.x(), foot_xy.y(), z);
    mean_z += z / kLegCount;
  }
  pose.trunk_pose.linear() = heading;
  pose.trunk_pose.translation() =
      Eigen::Vector3d(xy.x(), xy.y(), mean_z + model.trunkOriginHeight(trunk_height) + drop);
  const Eigen::Isometry3d without_drop = Eigen::Translation3d(0.0, 0.0, -drop) * pose.trunk_pose;
  for (int l = 0; l < kLegCount; ++l) {
    const IKResult ik =
        solveLegIKForFoothold(model, l, without_drop, pose.footholds[static_cast<std::size_t>(l)]);
    if (!ik.ok) {
      throw InputError("start pose: leg " + std::string(legName(l)) + " cannot reach the ground (" +
                       std::string(toString(ik.reason)) +
                       "); choose another start or trunk height");
    }
    pose.joints[static_cast<std::size_t>(l)] = ik.angles;
  }
  return pose;
}

}  // namespace foothold

namespace foothold {
namespace {

// Refinements of the trunk height from the chosen footholds: the footholds
// depend (through reachability) on the trunk height and the height on the
// footholds; two rounds settle it to well under a millimetre.
constexpr int kHeightRounds = 3;
// The underside must clear the terrain right under the trunk by this much
// for a pose to count as standing [m].
constexpr double kUndersideTolerance = 0.003;

std::string formatPoint(const Eigen::Vector2d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f)", p.x(), p.y());
  return buffer;
}

std::string formatMetres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f m", v);
  return buffer;
}

// One attempt: a pose at (xy, yaw) with clearance h, or the reason there is none.
struct Attempt {
  bool ok = false;
  StandingPose pose;
  std::string why;
};

Attempt tryStandingPose(const HexapodModel& model, const GaitParams& gait, FootholdSource& source,
                        const Eigen::Vector2d& xy, double yaw, double h, double support_radius,
                        bool allow_nominal) {
  Attempt a;
  const Eigen::Matrix3d heading = rotationFromRollPitchYaw(0.0, 0.0, yaw);
  std::array<Eigen::Vector2d, kLegCount> nominal_xy{};
  double support = 0.0;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    nominal_xy[ls] = xy + (heading * model.nominalFootInTrunk(l, h)).head<2>();
    const double z = source.terrainHeight(nominal_xy[ls]);
    if (!std::isfinite(z)) {
      a.why =
          "no terrain under leg " + std::string(legName(l)) + " at " + formatPoint(nominal_xy[ls]);
      return a;
    }
    support += z / kLegCount;
  }
  const double under = highestTerrainUnderTrunk(model, source, xy, yaw);
  double z = trunkOriginOverFootholds(model, support, h, under, gait.trunk_terrain_clearance);
  // The body-clearance bound of walking (trunk_support_clearance): the six
  // footholds' mean must leave the trunk clear of the terrain under it.
  const double support_min =
      gait.trunk_support_clearance > 0.0 && std::isfinite(under)
          ? under + gait.trunk_support_clearance - model.stance().max_trunk_height
          : -std::numeric_limits<double>::infinity();
  std::array<double, kLegCount> expected{};
  for (int l = 0; l < kLegCount; ++l) {
    expected[static_cast<std::size_t>(l)] =
        source.terrainHeight(nominal_xy[static_cast<std::size_t>(l)]);
  }
  auto poseAt = [&](double origin_z) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = heading;
    pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), origin_z);
    return pose;
  };
  for (int round = 0; round < kHeightRounds; ++round) {
    FootholdRequest request;
    // Each foot is assessed as if it came down as in walking: along the
    // gait's touch-down direction, heading forward (a learned surface knows
    // the coefficients of that direction only).
    const double angle = gait.touchdown_angle;
    request.touchdown_direction = Eigen::Vector3d(
        std::cos(angle) * std::cos(yaw), std::cos(angle) * std::sin(yaw), -std::sin(angle));
    request.support_radius = support_radius;
    request.wall_radius = gait.foot_support_radius;
    request.support_drop = gait.foot_support_drop;
    request.trunk_at_touchdown = poseAt(z);
    request.trunk_at_lift_off = request.trunk_at_touchdown;
    support = 0.0;
    for (int l = 0; l < kLegCount; ++l) {
      const auto ls = static_cast<std::size_t>(l);
      request.leg = l;
      request.nominal_xy = nominal_xy[ls];
      if (std::isfinite(support_min)) {
        double others = 0.0;
        for (int k = 0; k < kLegCount; ++k) {
          if (k == l) continue;
          const auto ks = static_cast<std::size_t>(k);
          others += k < l ? a.pose.footholds[ks].z() : expected[ks];
        }
        request.lowest_height = kLegCount * support_min - others;
      }
      ProvidedFoothold answer = source.choose(request);
      a.pose.acceptable[ls] = answer.found;
      if (!answer.found) {
        if (!allow_nominal) {
          a.why = "no acceptable foothold for leg " + std::string(legName(l)) + " around " +
                  formatPoint(nominal_xy[ls]);
          return a;
        }
        // As a step that is not achievable: the nominal foothold.
        answer.position = Eigen::Vector3d(nominal_xy[ls].x(), nominal_xy[ls].y(),
                                          source.terrainHeight(nominal_xy[ls]));
      }
      a.pose.choices[ls] = answer;
      a.pose.footholds[ls] = answer.position;
      support += answer.position.z() / kLegCount;
    }
    z = trunkOriginOverFootholds(model, support, h, under, gait.trunk_terrain_clearance);
  }
  // The underside over the terrain right under the trunk (no margin).
  const double bottom = z - 0.5 * model.trunk().size.z();
  const double right_under = highestTerrainUnderTrunk(model, source, xy, yaw, 0.0);
  if (std::isfinite(right_under) && bottom < right_under + kUndersideTolerance) {
    a.why = "the trunk would touch the terrain under it (its underside " +
            formatMetres(right_under + kUndersideTolerance - bottom) + " too low)";
    return a;
  }
  a.pose.trunk_pose = poseAt(z);
  a.pose.trunk_height = h;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const IKResult ik = solveLegIKForFoothold(model, l, a.pose.trunk_pose, a.pose.footholds[ls]);
    if (!ik.ok) {
      a.why = "leg " + std::string(legName(l)) + " cannot reach its foothold (" +
              std::string(toString(ik.reason)) + ")";
      return a;
    }
    a.pose.joints[ls] = ik.angles;
  }
  a.ok = true;
  return a;
}

}  // namespace

void StartAreaParams::validate() const {
  if (!(std::isfinite(radius) && radius >= 0.0)) {
    throw InputError("start area radius must be a finite length >= 0 m");
  }
  if (!(std::isfinite(step) && step > 0.0)) {
    throw InputError("start area step must be a finite length > 0 m");
  }
  if (!(std::isfinite(drop) && drop >= 0.0)) {
    throw InputError("start area drop must be a finite length >= 0 m");
  }
}

StandingPose chooseStandingPose(const HexapodModel& model, const GaitParams& gait,
                                FootholdSource& source, const Eigen::Vector2d& xy, double yaw,
                                const StartAreaParams& area) {
  if (!xy.allFinite() || !std::isfinite(yaw)) {
    throw InputError("start pose: position and yaw must be finite");
  }
  area.validate();
  gait.validate();
  const StanceParams& stance = model.stance();
  const double h0 = gait.trunk_height.value_or(stance.trunk_height);
  // Clearances: the gait's, then alternately higher and lower.
  std::vector<double> clearances{h0};
  const double step = gait.height_search_step;
  for (int k = 1; k * step <= stance.max_trunk_height - stance.min_trunk_height + 1e-12; ++k) {
    for (int sign : {+1, -1}) {
      const double h = h0 + sign * k * step;
      if (h >= stance.min_trunk_height - 1e-12 && h <= stance.max_trunk_height + 1e-12) {
        clearances.push_back(h);
      }
    }
  }
  // Places: the requested one, then the grid of the start area, nearest first.
  std::vector<Eigen::Vector2d> places{xy};
  const int n = static_cast<int>(std::floor(area.radius / area.step + 1e-9));
  std::vector<std::pair<double, Eigen::Vector2d>> ring;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (i == 0 && j == 0) continue;
      const Eigen::Vector2d d(i * area.step, j * area.step);
      if (d.norm() <= area.radius + 1e-12) ring.emplace_back(d.norm(), xy + d);
    }
  }
  std::stable_sort(ring.begin(), ring.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, p] : ring)
    places.push_back(p);

  // First a pose on six acceptable footholds anywhere in the start area;
  // then one where a leg without an acceptable foothold takes its nominal
  // one, as a step that is not achievable does.
  std::string first_reason;
  const std::vector<double> radii = footSupportRadii(model.leg().foot.radius, gait);
  for (bool allow_nominal : {false, true}) {
    for (double radius : radii) {
      for (const Eigen::Vector2d& place : places) {
        for (double h : clearances) {
          Attempt a = tryStandingPose(model, gait, source, place, yaw, h, radius, allow_nominal);
          if (a.ok) {
            a.pose.trunk_pose.translation().z() += area.drop;
            return a.pose;
          }
          if (allow_nominal && first_reason.empty()) first_reason = a.why;
        }
      }
      if (allow_nominal) break;  // the nominal fallback needs no support test
    }
  }
  throw StartPoseError(
      "start pose: no standing pose within " + formatMetres(area.radius) + " of " +
      formatPoint(xy) + " for any trunk clearance in [" + formatMetres(stance.min_trunk_height) +
      ", " + formatMetres(stance.max_trunk_height) + "]; at the start itself: " + first_reason);
}

}  // namespace foothold
