#include "foothold/mapping/structured_light_sensor.hpp"

#include <cmath>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// Upper bounds that keep a typo from allocating gigabytes or looping forever.
constexpr int kMaxPointsPerStripe = 100000;
constexpr double kMaxFrameRate = 10000.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("structured-light sensor: " + what);
}

}  // namespace

void StructuredLightSensorParams::validate() const {
  require(projector_position.allFinite(), "projector.position must be three finite numbers [m]");
  require(camera_position.allFinite(), "camera.position must be three finite numbers [m]");
  require(std::isfinite(projector_roll) && std::isfinite(projector_pitch) &&
              std::isfinite(projector_yaw),
          "projector.roll_deg, pitch_deg and yaw_deg must be finite");
  require(std::isfinite(fan_angle) && fan_angle > 0.0 && fan_angle < std::numbers::pi,
          "projector.fan_angle_deg must lie in (0, 180), got " +
              formatRounded(fan_angle * kDegreesPerRadian));
  require(points_per_stripe >= 1 && points_per_stripe <= kMaxPointsPerStripe,
          "projector.points_per_stripe must lie in [1, " + std::to_string(kMaxPointsPerStripe) +
              "], got " + std::to_string(points_per_stripe));
  require(std::isfinite(frame_rate) && frame_rate > 0.0 && frame_rate <= kMaxFrameRate,
          "frame_rate must lie in (0, " + formatNumber(kMaxFrameRate) + "] Hz, got " +
              formatNumber(frame_rate));
  require(std::isfinite(max_range) && max_range > 0.0,
          "max_range must be a positive number of metres, got " + formatNumber(max_range));
  noise.validate();
  require(std::isfinite(artifact_probability) && artifact_probability >= 0.0 &&
              artifact_probability <= 1.0,
          "artifacts.probability_per_frame must lie in [0, 1], got " +
              formatNumber(artifact_probability));
  require(std::isfinite(artifact_magnitude) && artifact_magnitude >= 0.0,
          "artifacts.magnitude must be a finite number >= 0 m, got " +
              formatNumber(artifact_magnitude));
  require(artifact_max_points >= 1 && artifact_max_points <= kMaxPointsPerStripe,
          "artifacts.max_points must lie in [1, " + std::to_string(kMaxPointsPerStripe) +
              "], got " + std::to_string(artifact_max_points));
  require(std::isfinite(occlusion_tolerance) && occlusion_tolerance >= 0.0,
          "occlusion_tolerance must be a finite number >= 0 m, got " +
              formatNumber(occlusion_tolerance));
}

Eigen::Isometry3d StructuredLightSensorParams::projectorInTrunk() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = projector_position;
  pose.linear() = (Eigen::AngleAxisd(projector_yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(projector_pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(projector_roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

void SensorFrame::clear() {
  points.clear();
  is_artifact.clear();
  lit_points.clear();
  occluded = 0;
  out_of_range = 0;
  artifacts = 0;
}

StructuredLightSensor::StructuredLightSensor(const StructuredLightSensorParams& params)
    : params_(params) {
  params_.validate();
  projector_in_trunk_ = params_.projectorInTrunk();
  const int n = params_.points_per_stripe;
  fan_directions_.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Evenly spread over the fan, from the right edge (−y) to the left one.
    const double alpha =
        n == 1 ? 0.0 : params_.fan_angle * (static_cast<double>(k) / (n - 1) - 0.5);
    fan_directions_.emplace_back(std::cos(alpha), std::sin(alpha), 0.0);
  }
}

Eigen::Isometry3d StructuredLightSensor::projectorPose(const Eigen::Isometry3d& trunk_pose) const {
  return trunk_pose * projector_in_trunk_;
}

Eigen::Vector3d StructuredLightSensor::cameraPosition(const Eigen::Isometry3d& trunk_pose) const {
  return trunk_pose * params_.camera_position;
}

void StructuredLightSensor::scan(const HeightfieldRaycaster& terrain,
                                 const Eigen::Isometry3d& trunk_pose, std::mt19937_64& rng,
                                 SensorFrame& frame) const {
  frame.clear();
  const Eigen::Isometry3d projector = projectorPose(trunk_pose);
  const Eigen::Vector3d camera = cameraPosition(trunk_pose);
  frame.projector_pose = projector;
  frame.camera_position = camera;
  const Eigen::Vector3d origin = projector.translation();
  const Eigen::Matrix3d rotation = projector.linear();
  const int n = params_.points_per_stripe;

  // One light spot per frame at most: which rays it covers and how far along
  // them its spurious points sit. Decided before the rays so that the noise
  // stream does not depend on whether a spot occurs.
  int spot_first = 0;
  int spot_end = 0;
  double spot_offset = 0.0;
  if (std::bernoulli_distribution(params_.artifact_probability)(rng)) {
    spot_first = std::uniform_int_distribution<int>(0, n - 1)(rng);
    spot_end = spot_first + std::uniform_int_distribution<int>(1, params_.artifact_max_points)(rng);
    const double sign = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
    spot_offset =
        sign * std::uniform_real_distribution<double>(0.5, 1.0)(rng) * params_.artifact_magnitude;
  }

  std::normal_distribution<double> unit_noise(0.0, 1.0);
  const double max_range_squared = params_.max_range * params_.max_range;
  // The last half cell before a lit point is its own surface patch, not an occluder.
  const double sight_end_margin = 0.5 * terrain.terrain().resolution();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d direction = rotation * fan_directions_[static_cast<std::size_t>(k)];
    const auto hit = terrain.firstHit(origin, direction, params_.max_range);
    if (!hit) continue;
    const Eigen::Vector3d lit = origin + *hit * direction;
    frame.lit_points.push_back(lit);

    if (k >= spot_first && k < spot_end) {
      // The camera takes the light spot for the stripe and triangulates it
      // onto the laser ray at the wrong range.
      frame.points.push_back(lit + spot_offset * direction);
      frame.is_artifact.push_back(1);
      ++frame.artifacts;
      continue;
    }
    const double range_squared = (lit - camera).squaredNorm();
    if (range_squared > max_range_squared) {
      ++frame.out_of_range;
      continue;
    }
    if (!terrain.lineOfSight(camera, lit, sight_end_margin, params_.occlusion_tolerance)) {
      ++frame.occluded;
      continue;
    }
    const double sigma = params_.noise.sigmaFromSquaredRange(range_squared);
    frame.points.push_back(lit + sigma * unit_noise(rng) * direction);
    frame.is_artifact.push_back(0);
  }
}

}  // namespace foothold
