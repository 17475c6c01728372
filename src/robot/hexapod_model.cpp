#include "foothold/robot/hexapod_model.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>

#include "foothold/core/angles.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw InputError(key + ": " + what);
}

void requirePositive(const std::string& key, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    fail(key, "must be a finite number > 0, got " + formatNumber(value));
  }
}

void requireNonNegative(const std::string& key, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    fail(key, "must be a finite number >= 0, got " + formatNumber(value));
  }
}

void validateLimits(const std::string& key, const JointLimits& limits) {
  if (!std::isfinite(limits.min) || !std::isfinite(limits.max)) {
    fail(key, "limits must be finite numbers");
  }
  if (!(limits.min < limits.max)) {
    fail(key, "inverted joint limits: min (" + formatRounded(limits.min * kDegreesPerRadian) +
                  " deg) must be less than max (" + formatRounded(limits.max * kDegreesPerRadian) +
                  " deg)");
  }
  if (limits.min < -std::numbers::pi || limits.max > std::numbers::pi) {
    fail(key, "limits must lie within [-180, 180] deg, got [" +
                  formatRounded(limits.min * kDegreesPerRadian) + ", " +
                  formatRounded(limits.max * kDegreesPerRadian) + "]");
  }
}

void validateJoint(const std::string& key, const JointParams& joint) {
  requirePositive(key + ".length", joint.length);
  requirePositive(key + ".mass", joint.mass);
  validateLimits(key + ".limits_deg", joint.limits);
  requirePositive(key + ".servo_gain", joint.servo.gain);
  requirePositive(key + ".max_torque", joint.servo.max_torque);
  requirePositive(key + ".max_speed_deg_per_s", joint.servo.max_speed);
}

double normaliseYaw(double yaw) {
  double wrapped = std::remainder(yaw, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

void validateMounts(std::array<LegMount, kLegCount>& mounts) {
  for (int leg = 0; leg < kLegCount; ++leg) {
    LegMount& mount = mounts[static_cast<std::size_t>(leg)];
    const std::string key = "mounts." + std::string(legName(leg));
    if (!mount.position.allFinite()) fail(key + ".position", "must be finite numbers");
    if (!std::isfinite(mount.yaw)) fail(key + ".yaw_deg", "must be a finite number");
    const double y = mount.position.y();
    if (isLeftLeg(leg) ? !(y > 0.0) : !(y < 0.0)) {
      fail(key + ".position", std::string(isLeftLeg(leg) ? "a left leg must be mounted at y > 0"
                                                         : "a right leg must be mounted at y < 0") +
                                  " (trunk frame: x forward, y left), got y = " + formatNumber(y));
    }
    mount.yaw = normaliseYaw(mount.yaw);
  }
}

void validateStanceRange(const StanceParams& stance) {
  requirePositive("nominal_stance.min_trunk_height", stance.min_trunk_height);
  requirePositive("nominal_stance.trunk_height", stance.trunk_height);
  requirePositive("nominal_stance.max_trunk_height", stance.max_trunk_height);
  if (!(stance.min_trunk_height <= stance.trunk_height &&
        stance.trunk_height <= stance.max_trunk_height)) {
    fail("nominal_stance", "need min_trunk_height <= trunk_height <= max_trunk_height, got " +
                               formatNumber(stance.min_trunk_height) + ", " +
                               formatNumber(stance.trunk_height) + ", " +
                               formatNumber(stance.max_trunk_height));
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (!stance.feet[static_cast<std::size_t>(leg)].allFinite()) {
      fail("nominal_stance.feet." + std::string(legName(leg)), "must be finite numbers");
    }
  }
}

}  // namespace

HexapodModel::HexapodModel() : HexapodModel(HexapodParams{}) {}

HexapodModel::HexapodModel(HexapodParams params) : params_(std::move(params)) {
  requirePositive("trunk.size[0] (length)", params_.trunk.size.x());
  requirePositive("trunk.size[1] (width)", params_.trunk.size.y());
  requirePositive("trunk.size[2] (thickness)", params_.trunk.size.z());
  requirePositive("trunk.mass", params_.trunk.mass);
  validateJoint("leg.coxa", params_.leg.coxa);
  validateJoint("leg.femur", params_.leg.femur);
  validateJoint("leg.tibia", params_.leg.tibia);
  requirePositive("leg.foot.radius", params_.leg.foot.radius);
  requirePositive("leg.foot.friction", params_.leg.foot.friction);
  validateMounts(params_.mounts);
  requireNonNegative("servo_error.dead_band_deg", params_.servo_error.dead_band);
  requireNonNegative("servo_error.reference_noise_deg", params_.servo_error.reference_noise);
  requireNonNegative("imu.angle_noise_deg", params_.imu.angle_noise);
  validateStanceRange(params_.stance);

  // The nominal stance must be a posture the robot can take over the whole
  // height range the controller may use, or the gait built on it fails.
  const StanceParams& stance = params_.stance;
  for (const double height :
       {stance.min_trunk_height, stance.trunk_height, stance.max_trunk_height}) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      const IKResult ik = solveLegIK(*this, leg, nominalFootInTrunk(leg, height));
      if (!ik.ok) {
        fail("nominal_stance.feet." + std::string(legName(leg)),
             "not reachable at trunk height " + formatNumber(height) + " m (" +
                 std::string(toString(ik.reason)) + ")");
      }
    }
  }
}

const LegMount& HexapodModel::mount(int leg) const {
  requireValidLeg(leg);
  return params_.mounts[static_cast<std::size_t>(leg)];
}

double HexapodModel::totalMass() const noexcept {
  return params_.trunk.mass + kLegCount * params_.leg.mass();
}

Eigen::Vector3d HexapodModel::nominalFootInTrunk(int leg) const {
  return nominalFootInTrunk(leg, params_.stance.trunk_height);
}

Eigen::Vector3d HexapodModel::nominalFootInTrunk(int leg, double trunk_height) const {
  requireValidLeg(leg);
  const Eigen::Vector2d& xy = params_.stance.feet[static_cast<std::size_t>(leg)];
  return {xy.x(), xy.y(), -trunkOriginHeight(trunk_height) + params_.leg.foot.radius};
}

}  // namespace foothold
