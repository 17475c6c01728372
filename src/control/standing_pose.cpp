#include "foothold/control/standing_pose.hpp"

#include <cmath>
#include <string>

#include "foothold/control/trunk_pose.hpp"
#include "foothold/core/error.hpp"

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
