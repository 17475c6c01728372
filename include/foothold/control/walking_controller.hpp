// The walking controller: tripod gait, swing and stance trajectories, body
// height and IMU levelling, and the foothold search of Belter et al. 2010, §IV-B.
//
// It reads RobotSensors and writes RobotCommand (robot_io.hpp), so the same
// code drives the simulator and a real robot. The gait is data: half-cycles
// alternate the two tripods of kTripodGroups; in each, one tripod swings
// while the other carries the trunk through one BodyStep of the path.
//
// One half-cycle:
//  1. Re-anchor: the commanded trunk pose takes the estimated position and
//     heading, and the stance feet are re-expressed from the measured joint
//     angles (so that drift and slip are not fought by the legs). The
//     heading is not corrected towards the plan: it drifts with slip, as on
//     the real robot, and the walk reports the heading error.
//  2. Transfer (cycle_time / 2): the trunk moves through its BodyStep along
//     a minimum-jerk profile; the swing feet lift, travel and come down to
//     the start of the touch-down approach over the nominal foothold (or, with
//     FootholdTiming::kBeforeSwing, over the foothold chosen now, clearing the
//     mapped terrain on the way).
//  3. Placement (trunk paused): with the paper's end-of-swing timing the
//     three swing legs now ask the FootholdSource for footholds; when none
//     is acceptable for some leg the trunk height is raised or lowered within
//     the model's range and the search repeated; if that fails the step is
//     "not achievable" and that leg takes its nominal foothold. Each foot then
//     moves over its foothold and comes down along the touch-down direction f
//     until it touches the ground, or gives up max_reach_depth below the
//     expected height.
// During stance the trunk height follows the mean height of the last six
// footholds plus the commanded clearance (rate limited) — optionally also
// trunk_terrain_clearance above the mapped terrain under the trunk; roll and pitch from
// the IMU are levelled by an integral correction of the commanded trunk
// orientation used for the legs' inverse kinematics.
//
// Before the first step the gait moves one tripod half a step ahead, so that
// every stance is centred on the nominal stance; after the last step it
// brings the feet back to the nominal stance and stands.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "foothold/control/foothold_source.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/control/walk_path.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/robot/robot_io.hpp"

namespace foothold {

/// What a leg is doing.
enum class LegPhase : std::uint8_t {
  kStance,   ///< on the ground, carrying the trunk
  kSwing,    ///< in the air, nominal swing trajectory
  kAdjust,   ///< in the air, moving over the foothold chosen after the swing
  kDescend,  ///< coming down along f, searching for ground
};

/// Something that happened to a leg during the last update.
struct GaitEvent {
  enum class Kind : std::uint8_t {
    kTouchDown,  ///< the leg ended its swing and is in stance from now on
    kLiftOff,    ///< the leg left the ground: its stance ended
  };
  Kind kind = Kind::kTouchDown;
  int leg = 0;
  double time = 0.0;  ///< [s]
  /// Touch-down: the source's answer for this step (found == false when the
  /// step was not achievable and the nominal foothold was used).
  ProvidedFoothold foothold;
  /// Touch-down: where the foot was sent (terrain point) [m].
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Touch-down: the nominal foothold the search was centred on [m].
  Eigen::Vector2d nominal_xy = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool achievable = true;  ///< touch-down: a foothold was found
  /// Touch-down: false when the search reached max_reach_depth without contact.
  bool ground_contact = true;
  /// Lift-off: length of the intended foot motion relative to the trunk
  /// during the stance that ended (|f_i| of the slippage ratio) [m].
  double intended_motion = std::numeric_limits<double>::quiet_NaN();
};

/// Tripod-gait walking controller. Holds references: the model and the
/// source must outlive it.
class WalkingController {
 public:
  /// `steps` is the plan (planBodySteps); an empty plan stands still.
  /// Validates `gait` (InputError), including its trunk height against the
  /// model's range.
  WalkingController(const HexapodModel& model, const GaitParams& gait, std::vector<BodyStep> steps,
                    FootholdSource& source);

  /// Takes the robot's present state as the start: every leg in stance where
  /// it is, commanded trunk pose = the estimate. Must be called once before update().
  void start(const RobotSensors& sensors);
  /// start(sensors) with the trunk clearance the start posture chose [m]
  /// (InputError outside the model's range).
  void start(const RobotSensors& sensors, double trunk_height);
  /// One control step: reads `sensors`, returns the joint targets. Events of
  /// this step are in events() until the next call.
  const RobotCommand& update(const RobotSensors& sensors);

  [[nodiscard]] bool finished() const noexcept { return stage_ == Stage::kFinished; }
  [[nodiscard]] std::span<const GaitEvent> events() const noexcept { return events_; }
  [[nodiscard]] LegPhase legPhase(int leg) const;
  /// The trunk pose the legs are currently commanded to hold (world).
  [[nodiscard]] const Eigen::Isometry3d& commandedTrunkPose() const noexcept { return commanded_; }
  /// Commanded trunk clearance [m] (changes when the foothold search moves the trunk).
  [[nodiscard]] double commandedTrunkHeight() const noexcept { return trunk_height_; }
  /// Heading at start plus every turn of the plan [rad] (valid after start()).
  [[nodiscard]] double finalCommandedHeading() const noexcept { return final_heading_; }
  /// Leg-steps for which no acceptable foothold was found even after moving the trunk.
  [[nodiscard]] int stepsNotAchievable() const noexcept { return steps_not_achievable_; }
  /// Control steps in which a stance leg's target was out of reach and was
  /// clamped (the trunk cannot be carried as commanded).
  [[nodiscard]] std::int64_t unreachableTargets() const noexcept { return unreachable_targets_; }
  /// Control steps in which a swing foot's target was out of reach and was
  /// clamped (typically the swing apex close to the trunk: the foot lifts
  /// as high as the joint limits allow).
  [[nodiscard]] std::int64_t clampedSwingTargets() const noexcept { return clamped_swing_targets_; }
  /// Legs whose stance target was out of reach and clamped in the last
  /// control step (bit l = leg l).
  [[nodiscard]] std::uint8_t clampedStanceLegs() const noexcept { return clamped_stance_legs_; }
  /// Where the leg's foot centre is meant to be when it stands: the foothold
  /// it was sent to (or stood on at the start) raised by the foot radius,
  /// world frame [m]. A stance foot far below it has dropped off its foothold.
  [[nodiscard]] const Eigen::Vector3d& plannedFootCentre(int leg) const;
  /// Half-cycles completed / planned (plan steps + 2).
  [[nodiscard]] int halfCyclesDone() const noexcept { return half_cycle_; }
  [[nodiscard]] int halfCycleCount() const noexcept { return static_cast<int>(cycles_.size()); }
  /// A generous upper bound of the walk's duration, for run time-outs [s].
  [[nodiscard]] double durationBound() const noexcept;

 private:
  enum class Stage : std::uint8_t {
    kNotStarted,
    kStandStart,
    kTransfer,
    kPlacement,
    kStandEnd,
    kFinished
  };
  struct HalfCycle {
    int swing_group = 0;
    BodyStep motion;  // trunk motion during this half-cycle
    BodyStep next;    // trunk motion of the next one (the swing feet's coming stance)
  };
  struct Leg {
    LegPhase phase = LegPhase::kStance;
    Eigen::Vector3d hold = Eigen::Vector3d::Zero();    // stance foot target (world)
    Eigen::Vector3d target = Eigen::Vector3d::Zero();  // current foot-centre target (world)
    Eigen::Vector3d touchdown_in_trunk = Eigen::Vector3d::Zero();
    bool stance_counted = false;  // the current stance began with a touch-down
    // Swing / adjust: a curve from `from` to `to` with apex height `apex`.
    Eigen::Vector3d from = Eigen::Vector3d::Zero();
    Eigen::Vector3d to = Eigen::Vector3d::Zero();
    double apex = 0.0;
    // Swing: the foot has left the ground, and the lift of the stumble
    // reflex (GaitParams::swing_reflex_lift) so far.
    bool airborne = false;
    double reflex_lift = 0.0;
    double move_start = 0.0;
    double move_duration = 1.0;
    // Touch-down plan.
    Eigen::Vector2d nominal_xy = Eigen::Vector2d::Zero();
    Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // f
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // expected foot centre at touch-down
    ProvidedFoothold choice;
    bool achievable = true;
    bool searched = false;
  };

  void beginHalfCycle(const RobotSensors& sensors);
  void endTransfer(const RobotSensors& sensors);
  void updatePlacement(const RobotSensors& sensors);
  void touchDown(int leg, const RobotSensors& sensors, bool contact);
  // The pitch the levelling holds the trunk at (0 = level).
  [[nodiscard]] double pitchTarget() const noexcept;
  // leg_ground_pitches_[l] for leg l's foothold just recorded.
  void recordGroundPitch(int leg);
  void chooseFootholds(const std::array<int, 3>& legs);
  // A foothold request for `leg` with the trunk at `trunk_height`: the trunk
  // poses, the gait's wall disc and support drop; the caller sets the edge
  // disc and the lowest height.
  [[nodiscard]] FootholdRequest footholdRequest(int leg, double trunk_height) const;
  void planApproach(Leg& leg, const Eigen::Vector3d& foothold) const;
  // The stumble reflex of a swing leg: lifts it while it touches the terrain.
  void updateSwingReflex(Leg& leg, bool contact, double dt) const;
  [[nodiscard]] double terrainUnderTrunk(const Eigen::Vector2d& xy, double yaw) const;
  [[nodiscard]] double clearanceAlong(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                      double margin) const;
  [[nodiscard]] double highestTerrainWithin(const Eigen::Vector2d& xy, double radius) const;
  [[nodiscard]] Eigen::Isometry3d poseAt(const Eigen::Vector2d& xy, double yaw, double z) const;
  [[nodiscard]] double supportHeight() const noexcept;
  void composeCommandedPose();
  void computeJointTargets(const RobotSensors& sensors);

  const HexapodModel* model_;
  GaitParams gait_;
  std::vector<BodyStep> plan_;
  FootholdSource* source_;
  std::vector<HalfCycle> cycles_;

  Stage stage_ = Stage::kNotStarted;
  double stage_start_ = 0.0;
  double last_time_ = 0.0;
  int half_cycle_ = 0;
  std::array<Leg, kLegCount> legs_{};
  std::vector<GaitEvent> events_;
  RobotCommand command_;

  // Commanded trunk state: position, heading, levelling corrections, clearance.
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
  double roll_correction_ = 0.0;
  double pitch_correction_ = 0.0;
  double trunk_height_ = 0.0;
  Eigen::Isometry3d commanded_ = Eigen::Isometry3d::Identity();
  // The current half-cycle's trunk path.
  Eigen::Vector2d start_xy_ = Eigen::Vector2d::Zero();
  double start_yaw_ = 0.0;
  Eigen::Vector2d end_xy_ = Eigen::Vector2d::Zero();
  double end_yaw_ = 0.0;
  // Heights of the last six footholds (ring buffer) [m].
  std::array<double, kLegCount> foothold_heights_{};
  // Each leg's last foothold (the ground under its foot at touch-down), for
  // the pitch the levelling may follow.
  std::array<Eigen::Vector3d, kLegCount> leg_footholds_{};
  // The ground's pitch at each of them (groundPitch; NaN unknown), with
  // pitch_steps_only.
  std::array<double, kLegCount> leg_ground_pitches_{};
  int next_foothold_slot_ = 0;

  double final_heading_ = 0.0;
  int steps_not_achievable_ = 0;
  std::int64_t unreachable_targets_ = 0;
  std::int64_t clamped_swing_targets_ = 0;
  bool stance_clamped_ = false;           // a stance target was clamped in the last step
  std::uint8_t clamped_stance_legs_ = 0;  // which ones (bit per leg)
  // Highest mapped terrain under the trunk on this half-cycle's path [m].
  double terrain_under_trunk_ = -std::numeric_limits<double>::infinity();
};

}  // namespace foothold
