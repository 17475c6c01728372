// The physics simulation of a hexapod walking on a terrain (ODE).
//
// One HexapodSimulation is one ODE world: the terrain as a height field, the
// robot as rigid bodies — a box trunk, three capsule links per leg, a sphere
// foot at the tip of each tibia — joined by hinges at the positions and axes
// legPose gives, each hinge driven by a proportional position servo with a
// speed and torque limit (an ODE hinge motor), with the real robot's
// foot-position error (servo dead band and reference noise, from the model).
// For speed only the feet collide, with the terrain only; whether the trunk
// touches the terrain is tested by sampling terrain heights under its
// underside. Friction is isotropic Coulomb friction with the model's foot
// coefficient (terrain_contact in src/sim, docs/simulator.md).
//
// Stepping follows MuJoCo's mj_step1/mj_step2 split: read sensors(), let a
// controller compute a RobotCommand, call step(command), repeat. A run ends
// with status() != kRunning when the robot falls (roll or pitch beyond the
// limit, or the trunk touching the terrain) or comes near the edge of the
// terrain; step() is then refused. A diverging simulation (a non-finite or
// exploding state) throws SimulationError. With the same seed, model,
// terrain, parameters, placement and commands, a run is bit-identical on one
// build, also when several simulations run in parallel threads.
//
// ODE types never appear here; the world lives behind a pointer.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "foothold/grid/grid.hpp"
#include "foothold/robot/body_geometry.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/robot/robot_io.hpp"
#include "foothold/sim/simulation_params.hpp"

namespace foothold {

/// Why a run stopped.
enum class SimulationStatus : std::uint8_t {
  kRunning,           ///< still going
  kFellTilt,          ///< roll or pitch beyond SimulationParams::fall_angle
  kFellTrunkContact,  ///< the trunk's underside touched the terrain
  kLeftTerrain,       ///< a foot or the trunk came within edge_margin of the field's edge
};

/// "running", "fell: tilt", "fell: trunk touched the terrain", "left the terrain".
[[nodiscard]] std::string_view toString(SimulationStatus status) noexcept;

/// True for the two fall statuses.
[[nodiscard]] constexpr bool isFall(SimulationStatus status) noexcept {
  return status == SimulationStatus::kFellTilt || status == SimulationStatus::kFellTrunkContact;
}

/// What the simulation knows and a robot would not: the true state.
struct SimulationTruth {
  double time = 0.0;                                                 ///< [s]
  Eigen::Isometry3d trunk_pose = Eigen::Isometry3d::Identity();      ///< trunk → world
  double roll = 0.0, pitch = 0.0, yaw = 0.0;                         ///< of trunk_pose [rad]
  Eigen::Vector3d trunk_velocity = Eigen::Vector3d::Zero();          ///< [m/s]
  Eigen::Vector3d trunk_angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s]
  std::array<LegAngles, kLegCount> joint_angles{};                   ///< [rad]
  std::array<Eigen::Vector3d, kLegCount> foot_centre{};              ///< [m]
  std::array<bool, kLegCount> foot_contact{};
  /// Contact points the collider returned for each foot in the last step.
  std::array<int, kLegCount> contact_count{};
  /// Mean of the foot's contact points in the last step; valid only when
  /// foot_contact is true [m].
  std::array<Eigen::Vector3d, kLegCount> contact_point{};
  /// Velocity of the foot's material point at its mean contact point,
  /// tangential to the contact (zero without contact): the sliding speed,
  /// free of the rolling of the sphere [m/s].
  std::array<Eigen::Vector3d, kLegCount> contact_slip_velocity{};
  /// Sum of the contact forces on each foot in the last step (world frame) [N].
  std::array<Eigen::Vector3d, kLegCount> contact_force{};
};

class HexapodSimulation {
 public:
  /// Builds the world: `terrain` becomes the height field (InputError if it
  /// has unknown cells or fewer than 2 × 2), the robot is built standing at
  /// the centre of the terrain with the nominal stance and must then be
  /// placed with place(). `seed` fixes ODE's solver randomness and every
  /// noise source (servo reference noise, IMU noise).
  HexapodSimulation(const HexapodModel& model, const HeightGrid& terrain,
                    const SimulationParams& params, std::uint64_t seed);
  ~HexapodSimulation();
  HexapodSimulation(const HexapodSimulation&) = delete;
  HexapodSimulation& operator=(const HexapodSimulation&) = delete;

  /// Puts the robot at rest with trunk pose `trunk_in_world` and joint angles
  /// `joints` (the servo references are set to them), resets the time to 0
  /// and the status to kRunning, and refreshes sensors() and truth().
  /// InputError when an angle is outside its joint limits or non-finite.
  void place(const Eigen::Isometry3d& trunk_in_world,
             const std::array<LegAngles, kLegCount>& joints);

  /// Applies `command` to the servos and advances one time step. Throws
  /// SimulationError when the state diverges, std::logic_error when the run
  /// has already ended (status() != kRunning).
  void step(const RobotCommand& command);

  /// Sensor readings after the last step (or place()).
  [[nodiscard]] const RobotSensors& sensors() const noexcept;
  /// True state after the last step (or place()).
  [[nodiscard]] const SimulationTruth& truth() const noexcept;
  [[nodiscard]] SimulationStatus status() const noexcept;
  /// Simulated time [s].
  [[nodiscard]] double time() const noexcept;
  /// Number of steps since place().
  [[nodiscard]] std::uint64_t steps() const noexcept;

  [[nodiscard]] const HexapodModel& model() const noexcept;
  [[nodiscard]] const SimulationParams& params() const noexcept;
  [[nodiscard]] const HeightGrid& terrain() const noexcept;

  /// Sizes of the bodies (for drawing).
  [[nodiscard]] BodyShapes bodyShapes() const noexcept;
  /// World poses of all bodies after the last step (or place()); writes into
  /// `out` so that recording every frame does not allocate.
  void bodyPoses(BodyPoses& out) const noexcept;

  /// Height [m] where a vertical ray cast down from (x, y, from_z) hits the
  /// height field, found by ODE's own ray collider; nullopt if it misses.
  /// For checking the height field's orientation.
  [[nodiscard]] std::optional<double> castRayDown(const Eigen::Vector2d& xy, double from_z) const;
  /// Height of the simulated surface at `xy` (ODE's triangulation) [m]; NaN outside.
  [[nodiscard]] double surfaceHeight(const Eigen::Vector2d& xy) const noexcept;
  /// Horizontal distance from `xy` to the terrain's edge [m]; negative outside.
  [[nodiscard]] double distanceToEdge(const Eigen::Vector2d& xy) const noexcept;

 private:
  struct World;
  std::unique_ptr<World> world_;
};

}  // namespace foothold
