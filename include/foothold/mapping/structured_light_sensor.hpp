// Simulated structured-light terrain sensor: laser stripe projector + camera.
//
// The projector on the front of the trunk fans a laser plane down onto the
// terrain ahead; a camera a few centimetres away sees the stripe and
// triangulates one 3-D point per ray of the fan. The simulation ray-casts each
// ray against the true terrain (HeightfieldRaycaster) and keeps the lit point
// only when the camera's line of sight to it is free (occlusion → missing
// data, as behind a tall obstacle). Each kept point is moved along its laser
// ray by Gaussian noise whose σ grows with the range from the camera
// (RangeNoiseModel), and with a small probability per frame a light spot
// replaces a few neighbouring stripe points by spurious ones (light-spot
// artifacts) displaced along their rays.
//
// Frames: x forward, y left, z up for the trunk and the projector; the
// projector's fan lies in its own x–y plane, centred on its x axis, and a
// positive mount pitch tilts it down. The model (StructuredLightSensor, built
// once from StructuredLightSensorParams) is immutable; a scan writes into a
// caller-owned SensorFrame and draws from a caller-owned seeded generator, so
// scans are repeatable and one model serves any number of robots.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "foothold/mapping/heightfield_raycaster.hpp"
#include "foothold/mapping/range_noise.hpp"

namespace foothold {

/// Parameters of the sensor. Defaults model Ragno (configs/ragno.yaml: a
/// 16 × 8 × 4 cm trunk walking 4 cm above the ground, so its origin is 6 cm
/// up): projector on a small mast 2 cm ahead of the trunk's front face and
/// 5 cm above its top, camera 4 cm below the projector, fan pitched 30° down,
/// so the stripe falls 22.5 cm ahead of the projector and is 30 cm wide
/// (configs/sensor.yaml).
struct StructuredLightSensorParams {
  /// Projector position in the trunk frame [m].
  Eigen::Vector3d projector_position{0.10, 0.0, 0.07};
  double projector_roll = 0.0;                               ///< about trunk x [rad]
  double projector_pitch = 30.0 * std::numbers::pi / 180.0;  ///< down-tilt about y [rad]
  double projector_yaw = 0.0;                                ///< about trunk z [rad]
  /// Camera (triangulation centre) position in the trunk frame [m].
  Eigen::Vector3d camera_position{0.10, 0.0, 0.03};
  /// Angular width of the laser fan, i.e. the stripe [rad], in (0, π).
  double fan_angle = 60.0 * std::numbers::pi / 180.0;
  int points_per_stripe = 200;         ///< rays in the fan, ≥ 1 (one ray: the centre)
  double frame_rate = 25.0;            ///< frames per second [Hz], > 0
  double max_range = 1.0;              ///< rays and points beyond this distance are lost [m], > 0
  RangeNoiseModel noise;               ///< range error along the laser ray
  double artifact_probability = 0.05;  ///< chance of one light spot per frame, in [0, 1]
  /// Range offset of a spurious point along its ray: ± U(0.5, 1) · magnitude [m], ≥ 0.
  double artifact_magnitude = 0.1;
  int artifact_max_points = 4;  ///< stripe points one light spot replaces: 1..this, ≥ 1
  /// Height tolerance of the camera line of sight [m]: terrain less than this
  /// above the sight line does not occlude (absorbs interpolation rounding).
  double occlusion_tolerance = 1e-4;

  /// Throws InputError naming the first parameter out of range.
  void validate() const;
  /// Pose of the projector in the trunk frame.
  [[nodiscard]] Eigen::Isometry3d projectorInTrunk() const;
};

/// One stripe image turned into points. The evaluation-only fields (marked)
/// are what a real sensor cannot know; a map must not use them.
struct SensorFrame {
  /// Measured points in the world frame [m], in fan order.
  std::vector<Eigen::Vector3d> points;
  /// Evaluation only: 1 where points[k] is an injected light-spot artifact.
  std::vector<std::uint8_t> is_artifact;
  /// Evaluation only: the true lit stripe points (every ray that hit the
  /// terrain, seen by the camera or not), world frame [m].
  std::vector<Eigen::Vector3d> lit_points;
  Eigen::Isometry3d projector_pose = Eigen::Isometry3d::Identity();  ///< world
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();         ///< world [m]
  int occluded = 0;      ///< lit points the camera could not see
  int out_of_range = 0;  ///< lit points farther than max_range from the camera
  int artifacts = 0;     ///< spurious points in `points`

  /// Empties the frame, keeping the buffers' capacity.
  void clear();
};

/// Immutable sensor model; scan() is const and thread-safe for distinct frames and generators.
class StructuredLightSensor {
 public:
  /// Validates `params` (InputError) and precomputes the fan's ray directions.
  explicit StructuredLightSensor(const StructuredLightSensorParams& params);

  [[nodiscard]] const StructuredLightSensorParams& params() const noexcept { return params_; }
  /// Time between frames [s].
  [[nodiscard]] double framePeriod() const noexcept { return 1.0 / params_.frame_rate; }
  /// World pose of the projector for trunk pose `trunk_pose` (trunk → world).
  [[nodiscard]] Eigen::Isometry3d projectorPose(const Eigen::Isometry3d& trunk_pose) const;
  /// World position of the camera for trunk pose `trunk_pose` [m].
  [[nodiscard]] Eigen::Vector3d cameraPosition(const Eigen::Isometry3d& trunk_pose) const;

  /// Takes one frame from trunk pose `trunk_pose` (trunk → world) over the
  /// true terrain behind `terrain`, drawing noise and artifacts from `rng`.
  /// Overwrites `frame`; allocates only while its buffers grow to one frame.
  void scan(const HeightfieldRaycaster& terrain, const Eigen::Isometry3d& trunk_pose,
            std::mt19937_64& rng, SensorFrame& frame) const;

 private:
  StructuredLightSensorParams params_;
  Eigen::Isometry3d projector_in_trunk_;
  std::vector<Eigen::Vector3d> fan_directions_;  // unit rays in the projector frame
};

}  // namespace foothold
