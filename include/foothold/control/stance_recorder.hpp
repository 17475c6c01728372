// Records every stance of a walk and its slip, from the controller's gait
// events and the feet's contacts: what the paper's slippage ratio r = d / |f|
// (Belter et al. 2010, §V-A) is measured from, on a simulated or a real robot.
//
// A stance opens at a touch-down event, with the planner's answer for that
// step, and closes at the lift-off that ends it. In between the recorder
// keeps the first and last contact point of the foot (d is the distance
// between them) and integrates the sliding velocity at the contact. A robot
// that measures contacts by kinematics gives contact points and a zero
// sliding velocity; the simulator gives the true ones.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "foothold/control/walking_controller.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/robot/leg_id.hpp"

namespace foothold {

/// One stance of one leg, from touch-down to lift-off.
struct StanceRecord {
  int leg = 0;
  double start_time = 0.0;  ///< touch-down [s]
  double end_time = 0.0;    ///< lift-off [s]
  /// The planner's answer for the cell it landed on (K1..K4, Q; NaN when the
  /// stance began without a search, e.g. the start posture).
  TerrainCoefficients coefficients{
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double q = std::numeric_limits<double>::quiet_NaN();
  bool searched = false;       ///< the stance began with a foothold search
  bool achievable = true;      ///< the search found an acceptable foothold
  bool ground_contact = true;  ///< the swing found the ground (not max reach depth)
  /// Planned foothold (terrain point) [m].
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The nominal foothold the search was centred on [m] (NaN without a search).
  Eigen::Vector2d nominal_xy = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// First and last contact point of the foot in this stance [m] (NaN: never in contact).
  Eigen::Vector3d first_contact =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d last_contact =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double slip_distance = std::numeric_limits<double>::quiet_NaN();  ///< d [m]
  /// |∫ v dt| of the foot's material point at the contact over the stance:
  /// the part of d that is sliding, not rolling of the sphere [m].
  double sliding_distance = 0.0;
  Eigen::Vector3d sliding = Eigen::Vector3d::Zero();                  ///< ∫ v dt [m]
  double intended_motion = std::numeric_limits<double>::quiet_NaN();  ///< |f| [m]
  /// r = d / |f|; NaN when the foot never touched or |f| < min_intended_motion
  /// (a standing stance).
  double slip = std::numeric_limits<double>::quiet_NaN();
};

/// The contact of every foot at one instant.
struct FootContacts {
  std::array<bool, kLegCount> in_contact{};
  /// Contact point in the world frame [m]; read only where in_contact.
  std::array<Eigen::Vector3d, kLegCount> point{};
  /// Velocity of the foot's material point at the contact, world frame [m/s]
  /// (zero when the robot cannot tell sliding from rolling).
  std::array<Eigen::Vector3d, kLegCount> sliding_velocity{};
};

/// Turns gait events and contacts into StanceRecords (the mutable state of
/// one walk).
class StanceRecorder {
 public:
  /// Stances whose intended foot motion is shorter than this get no slip
  /// ratio: standing, not walking (the start and end postures) [m].
  static constexpr double kMinIntendedMotion = 5e-3;

  /// Every leg starts in a stance on its start foothold, without a search.
  explicit StanceRecorder(const std::array<Eigen::Vector3d, kLegCount>& start_footholds);

  /// Reads the events of the controller's last update: a lift-off closes the
  /// leg's stance, a touch-down opens one and takes `contacts` (the state
  /// the update saw) as its first observation over `dt` [s].
  void handleEvents(std::span<const GaitEvent> events, const FootContacts& contacts, double dt);
  /// Accumulates `contacts`, held for `dt` [s], into every open stance.
  void observe(const FootContacts& contacts, double dt);

  /// The closed stances, in the order they closed.
  [[nodiscard]] const std::vector<StanceRecord>& stances() const noexcept { return closed_; }
  /// Moves the closed stances out (the recorder keeps the open ones).
  [[nodiscard]] std::vector<StanceRecord> takeStances() noexcept;

 private:
  void track(StanceRecord& record, const FootContacts& contacts, double dt) const;

  std::array<std::optional<StanceRecord>, kLegCount> open_{};
  std::vector<StanceRecord> closed_;
};

}  // namespace foothold
