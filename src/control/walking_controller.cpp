#include "foothold/control/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foothold/control/foothold_pitch.hpp"
#include "foothold/control/trunk_clearance.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/leg_kinematics.hpp"
#include "foothold/robot/trunk_pose.hpp"

namespace foothold {
namespace {

// Swing shape, as fractions of the move: the foot rises during the first
// kRise, travels horizontally between kTravelStart and kTravelEnd, and comes
// down during the last kRise.
constexpr double kRise = 0.3;
constexpr double kTravelStart = 0.1;
constexpr double kTravelEnd = 0.9;
// A chosen foothold closer than this to the nominal one needs no adjust move [m].
constexpr double kSameFoothold = 1e-3;

// Minimum-jerk blend 0 → 1 of s ∈ [0, 1].
double minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

Eigen::Vector2d rotate(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Point of a swing-shaped curve at progress tau ∈ [0, 1].
Eigen::Vector3d swingPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double apex,
                           double tau) {
  const double travel = minimumJerk((tau - kTravelStart) / (kTravelEnd - kTravelStart));
  Eigen::Vector3d p;
  p.head<2>() = from.head<2>() + travel * (to.head<2>() - from.head<2>());
  if (tau < kRise) {
    p.z() = from.z() + (apex - from.z()) * minimumJerk(tau / kRise);
  } else if (tau > 1.0 - kRise) {
    p.z() = apex + (to.z() - apex) * minimumJerk((tau - (1.0 - kRise)) / kRise);
  } else {
    p.z() = apex;
  }
  return p;
}

}  // namespace

WalkingController::WalkingController(const HexapodModel& model, const GaitParams& gait,
                                     std::vector<BodyStep> steps, FootholdSource& source)
    : model_(&model), gait_(gait), plan_(std::move(steps)), source_(&source) {
  gait_.validate();
  const StanceParams& stance = model.stance();
  trunk_height_ = gait_.trunk_height.value_or(stance.trunk_height);
  if (trunk_height_ < stance.min_trunk_height || trunk_height_ > stance.max_trunk_height) {
    throw InputError("gait parameter trunk_height: " + std::to_string(trunk_height_) +
                     " m is outside the robot's range [" + std::to_string(stance.min_trunk_height) +
                     ", " + std::to_string(stance.max_trunk_height) + "] m");
  }
  for (const BodyStep& s : plan_) {
    if (!std::isfinite(s.dx) || !std::isfinite(s.dy) || !std::isfinite(s.dyaw)) {
      throw InputError("walking controller: a body step is not finite");
    }
  }
  // The gait as data: a preparatory half-cycle (one tripod half a step
  // ahead), one half-cycle per body step, a closing one (feet back to the
  // nominal stance). Half-cycle k swings tripod (k + 1) mod 2.
  if (!plan_.empty()) {
    const std::size_t n = plan_.size();
    cycles_.reserve(n + 2);
    for (std::size_t k = 0; k <= n + 1; ++k) {
      HalfCycle c;
      c.swing_group = static_cast<int>((k + 1) % 2);
      if (k >= 1 && k <= n) c.motion = plan_[k - 1];
      if (k < n) c.next = plan_[k];
      cycles_.push_back(c);
    }
  }
  events_.reserve(2 * kLegCount);
}

LegPhase WalkingController::legPhase(int leg) const {
  requireValidLeg(leg);
  return legs_[static_cast<std::size_t>(leg)].phase;
}

const Eigen::Vector3d& WalkingController::plannedFootCentre(int leg) const {
  requireValidLeg(leg);
  return legs_[static_cast<std::size_t>(leg)].centre;
}

double WalkingController::durationBound() const noexcept {
  // Transfer plus the slowest possible placement (adjust, then the deepest
  // descent) per half-cycle, and the two standing phases; doubled.
  const double descent =
      (gait_.approach_distance + gait_.max_reach_depth / std::sin(gait_.touchdown_angle) + 0.05) /
      gait_.touchdown_speed;
  const double adjust = 0.2 / gait_.adjust_speed + 0.1;
  const double per_cycle = 0.5 * gait_.cycle_time + descent + adjust;
  return 2.0 * (2.0 * gait_.stand_time + static_cast<double>(cycles_.size()) * per_cycle) + 1.0;
}

double WalkingController::supportHeight() const noexcept {
  double sum = 0.0;
  for (double z : foothold_heights_)
    sum += z;
  return sum / kLegCount;
}

Eigen::Isometry3d WalkingController::poseAt(const Eigen::Vector2d& xy, double yaw, double z) const {
  return poseFromRollPitchYaw(Eigen::Vector3d(xy.x(), xy.y(), z), roll_correction_,
                              pitch_correction_, yaw);
}

void WalkingController::composeCommandedPose() {
  commanded_ = poseFromRollPitchYaw(position_, roll_correction_, pitch_correction_, yaw_);
}

void WalkingController::start(const RobotSensors& sensors, double trunk_height) {
  const StanceParams& stance = model_->stance();
  if (!(trunk_height >= stance.min_trunk_height - 1e-12 &&
        trunk_height <= stance.max_trunk_height + 1e-12)) {
    throw InputError("walking controller: start trunk height " + std::to_string(trunk_height) +
                     " m is outside the robot's range [" + std::to_string(stance.min_trunk_height) +
                     ", " + std::to_string(stance.max_trunk_height) + "] m");
  }
  trunk_height_ = trunk_height;
  start(sensors);
}

void WalkingController::start(const RobotSensors& sensors) {
  const RollPitchYaw rpy = rollPitchYaw(sensors.trunk_pose.linear());
  position_ = sensors.trunk_pose.translation();
  yaw_ = rpy.yaw;
  roll_correction_ = 0.0;
  pitch_correction_ = 0.0;
  composeCommandedPose();
  const double radius = model_->leg().foot.radius;
  for (int l = 0; l < kLegCount; ++l) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    leg = Leg{};
    leg.phase = LegPhase::kStance;
    leg.hold = commanded_ * legFK(*model_, l, sensors.joint_angles[static_cast<std::size_t>(l)]);
    leg.target = leg.hold;
    leg.touchdown_in_trunk = commanded_.inverse() * leg.hold;
    leg.centre = leg.hold;
    leg.stance_counted = true;
    foothold_heights_[static_cast<std::size_t>(l)] = leg.hold.z() - radius;
    leg_footholds_[static_cast<std::size_t>(l)] = leg.hold - Eigen::Vector3d(0, 0, radius);
    recordGroundPitch(l);
  }
  next_foothold_slot_ = 0;
  final_heading_ = yaw_;
  for (const BodyStep& s : plan_)
    final_heading_ += s.dyaw;
  half_cycle_ = 0;
  steps_not_achievable_ = 0;
  unreachable_targets_ = 0;
  clamped_swing_targets_ = 0;
  stance_clamped_ = false;
  // The body height rule holds from the first control step: the trunk
  // must not settle onto a stone it stands over.
  terrain_under_trunk_ = gait_.trunk_terrain_clearance > 0.0 || gait_.trunk_support_clearance > 0.0
                             ? terrainUnderTrunk(position_.head<2>(), yaw_)
                             : -std::numeric_limits<double>::infinity();
  last_time_ = sensors.time;
  stage_ = Stage::kStandStart;
  stage_start_ = sensors.time;
  computeJointTargets(sensors);
}

const RobotCommand& WalkingController::update(const RobotSensors& sensors) {
  if (stage_ == Stage::kNotStarted) {
    throw std::logic_error("WalkingController::update before start");
  }
  events_.clear();
  const double t = sensors.time;
  const double dt = std::max(0.0, t - last_time_);
  last_time_ = t;

  // Levelling: integral correction of the commanded roll and pitch. It
  // holds while a stance leg is at the end of its reach (anti-windup: the
  // legs could not follow a larger correction).
  if (!stance_clamped_) {
    const double limit = gait_.max_levelling;
    roll_correction_ =
        std::clamp(roll_correction_ - gait_.levelling_gain * sensors.imu_roll * dt, -limit, limit);
    pitch_correction_ = std::clamp(
        pitch_correction_ - gait_.levelling_gain * (sensors.imu_pitch - pitchTarget()) * dt, -limit,
        limit);
  }

  // Body height: the mean of the last six footholds plus the clearance,
  // and (optionally) the underside clear of the mapped terrain under it.
  const double z_target = trunkOriginOverFootholds(
      *model_, supportHeight(), trunk_height_, terrain_under_trunk_, gait_.trunk_terrain_clearance);
  const double dz_max = gait_.height_rate * dt;
  position_.z() += std::clamp(z_target - position_.z(), -dz_max, dz_max);

  switch (stage_) {
    case Stage::kStandStart:
      if (t - stage_start_ >= gait_.stand_time) {
        if (cycles_.empty()) {
          stage_ = Stage::kStandEnd;
          stage_start_ = t;
        } else {
          beginHalfCycle(sensors);
        }
      }
      break;
    case Stage::kTransfer: {
      const double duration = 0.5 * gait_.cycle_time;
      const double tau = std::min(1.0, (t - stage_start_) / duration);
      const HalfCycle& cycle = cycles_[static_cast<std::size_t>(half_cycle_)];
      const double s = minimumJerk(tau);
      position_.head<2>() =
          start_xy_ + rotate(start_yaw_, s * Eigen::Vector2d(cycle.motion.dx, cycle.motion.dy));
      yaw_ = start_yaw_ + s * cycle.motion.dyaw;
      for (int l : kTripodGroups[static_cast<std::size_t>(cycle.swing_group)]) {
        Leg& leg = legs_[static_cast<std::size_t>(l)];
        updateSwingReflex(leg, sensors.foot_contact[static_cast<std::size_t>(l)], dt);
        leg.target = swingPoint(leg.from, leg.to, leg.apex, tau) +
                     Eigen::Vector3d(0.0, 0.0, leg.reflex_lift);
      }
      if (tau >= 1.0) endTransfer(sensors);
      break;
    }
    case Stage::kPlacement:
      updatePlacement(sensors);
      break;
    case Stage::kStandEnd:
      if (t - stage_start_ >= gait_.stand_time) stage_ = Stage::kFinished;
      break;
    case Stage::kFinished:
    case Stage::kNotStarted:
      break;
  }
  composeCommandedPose();
  computeJointTargets(sensors);
  return command_;
}

void WalkingController::beginHalfCycle(const RobotSensors& sensors) {
  const HalfCycle& cycle = cycles_[static_cast<std::size_t>(half_cycle_)];
  const double t = sensors.time;

  // 1. Re-anchor the commanded pose on the estimate; re-express the feet.
  const RollPitchYaw estimate = rollPitchYaw(sensors.trunk_pose.linear());
  position_ = sensors.trunk_pose.translation();
  yaw_ = estimate.yaw;
  composeCommandedPose();
  for (int l = 0; l < kLegCount; ++l) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    leg.hold = commanded_ * legFK(*model_, l, sensors.joint_angles[static_cast<std::size_t>(l)]);
    leg.target = leg.hold;
  }

  // The trunk path of this half-cycle.
  start_xy_ = position_.head<2>();
  start_yaw_ = yaw_;
  end_xy_ = start_xy_ + rotate(start_yaw_, Eigen::Vector2d(cycle.motion.dx, cycle.motion.dy));
  end_yaw_ = start_yaw_ + cycle.motion.dyaw;
  if (gait_.trunk_terrain_clearance > 0.0 || gait_.trunk_support_clearance > 0.0) {
    terrain_under_trunk_ =
        std::max(terrainUnderTrunk(start_xy_, start_yaw_), terrainUnderTrunk(end_xy_, end_yaw_));
  }

  // 2. Lift the swing tripod and plan its swings.
  const double radius = model_->leg().foot.radius;
  const Eigen::Vector2d mid_xy =
      end_xy_ + rotate(end_yaw_, 0.5 * Eigen::Vector2d(cycle.next.dx, cycle.next.dy));
  const double mid_yaw = end_yaw_ + 0.5 * cycle.next.dyaw;
  const auto& group = kTripodGroups[static_cast<std::size_t>(cycle.swing_group)];
  for (int l : group) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    if (leg.stance_counted) {
      GaitEvent event;
      event.kind = GaitEvent::Kind::kLiftOff;
      event.leg = l;
      event.time = t;
      event.intended_motion = (commanded_.inverse() * leg.hold - leg.touchdown_in_trunk).norm();
      events_.push_back(event);
    }
    leg.phase = LegPhase::kSwing;
    leg.airborne = false;
    leg.reflex_lift = 0.0;
    leg.searched = false;
    leg.achievable = true;
    leg.choice = ProvidedFoothold{};
    leg.from = leg.hold;
    // The nominal foothold: where the foot stands at mid-stance in the nominal stance.
    const Eigen::Vector3d nominal = model_->nominalFootInTrunk(l, trunk_height_);
    leg.nominal_xy = mid_xy + rotate(mid_yaw, nominal.head<2>());
    Eigen::Vector2d heading = leg.nominal_xy - leg.from.head<2>();
    if (heading.norm() < 1e-3) heading = rotate(end_yaw_, Eigen::Vector2d::UnitX());
    heading.normalize();
    const double a = gait_.touchdown_angle;
    leg.direction =
        Eigen::Vector3d(std::cos(a) * heading.x(), std::cos(a) * heading.y(), -std::sin(a));
    double expected = source_->terrainHeight(leg.nominal_xy);
    if (!std::isfinite(expected)) expected = supportHeight();
    leg.choice.position = Eigen::Vector3d(leg.nominal_xy.x(), leg.nominal_xy.y(), expected);
  }
  if (gait_.select_at == FootholdTiming::kBeforeSwing) chooseFootholds(group);
  for (int l : group) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    const Eigen::Vector3d foothold =
        leg.searched && leg.choice.found
            ? leg.choice.position
            : Eigen::Vector3d(leg.nominal_xy.x(), leg.nominal_xy.y(), leg.choice.position.z());
    planApproach(leg, foothold);
    leg.to = leg.centre - leg.direction * gait_.approach_distance;
    leg.apex = std::max(leg.from.z(), leg.to.z()) + gait_.step_height;
    if (gait_.select_at == FootholdTiming::kBeforeSwing) {
      leg.apex = std::max(std::max(leg.from.z(), leg.to.z()) + 0.5 * gait_.step_height,
                          clearanceAlong(leg.from, leg.to, radius + gait_.swing_margin));
    } else if (gait_.swing_over_mapped_terrain) {
      if (gait_.swing_end_radius > 0.0) {
        // The foothold chosen at the end of the swing may lie on the stone
        // beside a nominal point in a gap: end the swing above both. Only
        // where the terrain around is a step higher (a gap or a hole; on
        // rough ground the paper's swing is kept).
        const double around =
            highestTerrainWithin(leg.to.head<2>(), radius + gait_.swing_end_radius);
        if (around > leg.choice.position.z() + gait_.foot_support_drop) {
          leg.to.z() = std::max(leg.to.z(), around + radius + gait_.swing_margin);
          leg.apex = std::max(leg.from.z(), leg.to.z()) + gait_.step_height;
        }
      }
      leg.apex = std::max(leg.apex, clearanceAlong(leg.from, leg.to, radius + gait_.swing_margin));
    }
    leg.move_start = t;
    leg.move_duration = 0.5 * gait_.cycle_time;
    leg.target = leg.from;
  }
  stage_ = Stage::kTransfer;
  stage_start_ = t;
}

void WalkingController::updateSwingReflex(Leg& leg, bool contact, double dt) const {
  if (gait_.swing_reflex_lift <= 0.0) return;
  if (!contact) {
    leg.airborne = true;
    return;
  }
  // Contact before the foot first left the ground is its lift-off.
  if (!leg.airborne) return;
  leg.reflex_lift =
      std::min(gait_.swing_reflex_lift, leg.reflex_lift + gait_.swing_reflex_speed * dt);
}

void WalkingController::planApproach(Leg& leg, const Eigen::Vector3d& foothold) const {
  leg.centre = footCentreOverFoothold(*model_, foothold);
}

double WalkingController::terrainUnderTrunk(const Eigen::Vector2d& xy, double yaw) const {
  return highestTerrainUnderTrunk(*model_, *source_, xy, yaw);
}

double WalkingController::clearanceAlong(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                         double margin) const {
  // Highest known terrain under the band the foot sphere sweeps along the
  // straight horizontal path (centre line and both rims), sampled every 5 mm:
  // a stone beside the centre line still catches the sphere.
  const Eigen::Vector2d a = from.head<2>();
  const Eigen::Vector2d b = to.head<2>();
  const double length = (b - a).norm();
  Eigen::Vector2d across = Eigen::Vector2d::Zero();
  if (length > 1e-9) across = Eigen::Vector2d(-(b - a).y(), (b - a).x()) / length;
  const double radius = model_->leg().foot.radius;
  const int samples = std::max(2, static_cast<int>(std::ceil(length / 0.005)) + 1);
  double highest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / (samples - 1));
    for (double side : {0.0, -radius, radius}) {
      const double z = source_->terrainHeight(p + side * across);
      if (std::isfinite(z)) highest = std::max(highest, z);
    }
  }
  return std::isfinite(highest) ? highest + margin : -std::numeric_limits<double>::infinity();
}

double WalkingController::highestTerrainWithin(const Eigen::Vector2d& xy, double radius) const {
  // Sampled every 2.5 mm, half the finest map resolution foothold uses.
  constexpr double kSpacing = 0.0025;
  const int n = static_cast<int>(std::floor(radius / kSpacing + 1e-9));
  double highest = -std::numeric_limits<double>::infinity();
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector2d d(i * kSpacing, j * kSpacing);
      if (d.squaredNorm() > radius * radius + 1e-12) continue;
      const double z = source_->terrainHeight(xy + d);
      if (std::isfinite(z)) highest = std::max(highest, z);
    }
  }
  return highest;
}

FootholdRequest WalkingController::footholdRequest(int l, double h) const {
  // Trunk poses at touch-down (end of this half-cycle) and at lift-off (end
  // of the coming stance) for a trunk clearance h.
  const HalfCycle& cycle = cycles_[static_cast<std::size_t>(half_cycle_)];
  const Eigen::Vector2d lift_xy =
      end_xy_ + rotate(end_yaw_, Eigen::Vector2d(cycle.next.dx, cycle.next.dy));
  const double lift_yaw = end_yaw_ + cycle.next.dyaw;
  const Leg& leg = legs_[static_cast<std::size_t>(l)];
  FootholdRequest r;
  r.leg = l;
  r.nominal_xy = leg.nominal_xy;
  r.touchdown_direction = leg.direction;
  const double z = supportHeight() + model_->trunkOriginHeight(h);
  r.trunk_at_touchdown = poseAt(end_xy_, end_yaw_, z);
  r.trunk_at_lift_off = poseAt(lift_xy, lift_yaw, z);
  r.wall_radius = gait_.foot_support_radius;
  r.support_drop = gait_.foot_support_drop;
  return r;
}

void WalkingController::chooseFootholds(const std::array<int, 3>& group) {
  // The body-clearance bound (trunk_support_clearance): the six footholds'
  // mean must stay at or above support_min. The three stance feet keep their
  // footholds (the ring slots the swing legs do not overwrite); the swing legs
  // are bounded one after the other, the later ones counted at their
  // expected height until chosen.
  const double support_min =
      gait_.trunk_support_clearance > 0.0 && std::isfinite(terrain_under_trunk_)
          ? terrain_under_trunk_ + gait_.trunk_support_clearance - model_->stance().max_trunk_height
          : -std::numeric_limits<double>::infinity();
  double stance_sum = 0.0;
  for (int k = 3; k < kLegCount; ++k)
    stance_sum +=
        foothold_heights_[static_cast<std::size_t>((next_foothold_slot_ + k) % kLegCount)];
  std::array<double, 3> expected{};
  for (std::size_t i = 0; i < 3; ++i) {
    expected[i] =
        std::max(legs_[static_cast<std::size_t>(group[i])].choice.position.z(), stance_sum / 3.0);
  }
  auto lowestFor = [&](std::size_t i, const std::array<ProvidedFoothold, 3>& chosen) {
    if (!std::isfinite(support_min)) return support_min;
    double others = stance_sum;
    for (std::size_t j = 0; j < 3; ++j) {
      if (j < i) others += chosen[j].found ? chosen[j].position.z() : expected[j];
      if (j > i) others += expected[j];
    }
    return kLegCount * support_min - others;
  };

  // Candidate clearances: the present one, then alternately higher and
  // lower by growing multiples of the search step, within the model's range.
  const StanceParams& stance = model_->stance();
  std::array<ProvidedFoothold, 3> first{};
  bool have_first = false;
  const double step = gait_.height_search_step;
  const int max_k =
      static_cast<int>(std::ceil((stance.max_trunk_height - stance.min_trunk_height) / step)) + 1;
  // The support disc shrinks towards the foot's own size when no foothold
  // with the full one exists (small stones), before the step counts as not
  // achievable.
  for (double radius : footSupportRadii(model_->leg().foot.radius, gait_)) {
    have_first = false;
    for (int k = 0; k <= max_k; ++k) {
      for (int sign : {+1, -1}) {
        if (k == 0 && sign < 0) continue;
        const double h = trunk_height_ + sign * k * step;
        if (h < stance.min_trunk_height - 1e-12 || h > stance.max_trunk_height + 1e-12) continue;
        std::array<ProvidedFoothold, 3> answers{};
        bool all = true;
        for (std::size_t i = 0; i < 3; ++i) {
          // Only the edge disc shrinks: a wall, or the sides of a gap or pit
          // (whose floor a small disc would accept), always counts at full
          // size (footholdRequest's wall_radius).
          FootholdRequest request = footholdRequest(group[i], h);
          request.lowest_height = lowestFor(i, answers);
          request.support_radius = radius;
          answers[i] = source_->choose(request);
          all = all && answers[i].found;
        }
        if (!have_first) {
          first = answers;
          have_first = true;
        }
        if (all) {
          trunk_height_ = h;
          for (std::size_t i = 0; i < 3; ++i) {
            Leg& leg = legs_[static_cast<std::size_t>(group[i])];
            leg.choice = answers[i];
            leg.achievable = true;
            leg.searched = true;
          }
          return;
        }
      }
    }
  }
  // Not achievable for some leg: keep the clearance, take what was found,
  // and the nominal foothold for the others.
  for (std::size_t i = 0; i < 3; ++i) {
    Leg& leg = legs_[static_cast<std::size_t>(group[i])];
    leg.searched = true;
    if (first[i].found) {
      leg.choice = first[i];
      leg.achievable = true;
    } else {
      const double expected = leg.choice.position.z();
      leg.choice = first[i];
      leg.choice.position = Eigen::Vector3d(leg.nominal_xy.x(), leg.nominal_xy.y(), expected);
      if (gait_.unachievable_fallback == UnachievableFallback::kRelaxed) {
        // The planner still knows more than the nominal foothold with a
        // guessed height: on rocks that guess puts the foot on a flank.
        FootholdRequest relaxed = footholdRequest(group[i], trunk_height_);
        relaxed.wall_radius = 0.0;
        relaxed.support_drop = std::numeric_limits<double>::infinity();
        const ProvidedFoothold answer = source_->choose(relaxed);
        if (answer.found) leg.choice = answer;
      }
      leg.achievable = false;
      ++steps_not_achievable_;
    }
  }
}

void WalkingController::endTransfer(const RobotSensors& sensors) {
  const double t = sensors.time;
  const HalfCycle& cycle = cycles_[static_cast<std::size_t>(half_cycle_)];
  const auto& group = kTripodGroups[static_cast<std::size_t>(cycle.swing_group)];
  position_.head<2>() = end_xy_;
  yaw_ = end_yaw_;
  if (gait_.select_at == FootholdTiming::kEndOfSwing) chooseFootholds(group);
  const double radius = model_->leg().foot.radius;
  for (int l : group) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    const Eigen::Vector3d approach_start = leg.to + Eigen::Vector3d(0.0, 0.0, leg.reflex_lift);
    planApproach(leg, leg.choice.position);
    const Eigen::Vector3d approach = leg.centre - leg.direction * gait_.approach_distance;
    if ((approach - approach_start).norm() > kSameFoothold) {
      leg.phase = LegPhase::kAdjust;
      leg.from = approach_start;
      leg.to = approach;
      leg.apex = std::max({leg.from.z(), leg.to.z(),
                           clearanceAlong(leg.from, leg.to, radius + gait_.adjust_clearance)}) +
                 gait_.adjust_clearance;
      const double path = (leg.to.head<2>() - leg.from.head<2>()).norm() +
                          (leg.apex - leg.from.z()) + (leg.apex - leg.to.z());
      leg.move_duration = std::max(0.05, path / gait_.adjust_speed);
    } else {
      leg.phase = LegPhase::kDescend;
      leg.from = approach_start;
      leg.to = approach_start;
    }
    leg.move_start = t;
  }
  stage_ = Stage::kPlacement;
  stage_start_ = t;
}

void WalkingController::updatePlacement(const RobotSensors& sensors) {
  const double t = sensors.time;
  const HalfCycle& cycle = cycles_[static_cast<std::size_t>(half_cycle_)];
  const auto& group = kTripodGroups[static_cast<std::size_t>(cycle.swing_group)];
  bool all_down = true;
  for (int l : group) {
    Leg& leg = legs_[static_cast<std::size_t>(l)];
    if (leg.phase == LegPhase::kAdjust) {
      const double tau = (t - leg.move_start) / leg.move_duration;
      leg.target = swingPoint(leg.from, leg.to, leg.apex, std::min(tau, 1.0));
      if (tau >= 1.0) {
        leg.phase = LegPhase::kDescend;
        leg.from = leg.to;
        leg.move_start = t;
      }
    } else if (leg.phase == LegPhase::kDescend) {
      if (sensors.foot_contact[static_cast<std::size_t>(l)]) {
        touchDown(l, sensors, true);
      } else {
        leg.target = leg.from + leg.direction * (gait_.touchdown_speed * (t - leg.move_start));
        if (leg.target.z() < leg.centre.z() - gait_.max_reach_depth) touchDown(l, sensors, false);
      }
    }
    all_down = all_down && leg.phase == LegPhase::kStance;
  }
  if (all_down) {
    ++half_cycle_;
    if (half_cycle_ < static_cast<int>(cycles_.size())) {
      beginHalfCycle(sensors);
    } else {
      stage_ = Stage::kStandEnd;
      stage_start_ = t;
    }
  }
}

double WalkingController::pitchTarget() const noexcept {
  // Level (the paper), or a fraction of the footholds' pitch (stairs).
  if (!(gait_.pitch_follows_footholds > 0.0)) return 0.0;
  const double pitch = gait_.pitch_steps_only ? stepPitch(leg_footholds_, leg_ground_pitches_, yaw_)
                                              : footholdPitch(leg_footholds_, yaw_);
  return gait_.pitch_follows_footholds * softDeadBand(pitch, gait_.pitch_dead_band);
}

void WalkingController::recordGroundPitch(int l) {
  // Asked of the source only when the option needs it: two height lookups
  // per touch-down.
  if (!gait_.pitch_steps_only || !(gait_.pitch_follows_footholds > 0.0)) return;
  const Eigen::Vector2d xy = leg_footholds_[static_cast<std::size_t>(l)].head<2>();
  const Eigen::Vector2d along =
      kGroundPitchHalfSpan * Eigen::Vector2d(std::cos(yaw_), std::sin(yaw_));
  leg_ground_pitches_[static_cast<std::size_t>(l)] =
      groundPitch(source_->terrainHeight(xy - along), source_->terrainHeight(xy + along));
}

void WalkingController::touchDown(int l, const RobotSensors& sensors, bool contact) {
  Leg& leg = legs_[static_cast<std::size_t>(l)];
  const Eigen::Vector3d foot =
      commanded_ * legFK(*model_, l, sensors.joint_angles[static_cast<std::size_t>(l)]);
  leg.hold = contact ? Eigen::Vector3d(foot + leg.direction * gait_.press_depth) : leg.target;
  leg.target = leg.hold;
  leg.phase = LegPhase::kStance;
  leg.stance_counted = true;
  leg.touchdown_in_trunk = commanded_.inverse() * leg.hold;
  const double ground = (contact ? foot.z() : leg.hold.z()) - model_->leg().foot.radius;
  foothold_heights_[static_cast<std::size_t>(next_foothold_slot_)] = ground;
  leg_footholds_[static_cast<std::size_t>(l)] = Eigen::Vector3d(leg.hold.x(), leg.hold.y(), ground);
  recordGroundPitch(l);
  next_foothold_slot_ = (next_foothold_slot_ + 1) % kLegCount;

  GaitEvent event;
  event.kind = GaitEvent::Kind::kTouchDown;
  event.leg = l;
  event.time = sensors.time;
  event.foothold = leg.choice;
  event.target = leg.centre - Eigen::Vector3d(0.0, 0.0, model_->leg().foot.radius);
  event.nominal_xy = leg.nominal_xy;
  event.achievable = leg.achievable;
  event.ground_contact = contact;
  events_.push_back(event);
}

void WalkingController::computeJointTargets(const RobotSensors& sensors) {
  (void)sensors;
  const Eigen::Isometry3d world_to_trunk = commanded_.inverse();
  IKOptions options;
  options.clamp_to_limits = true;
  bool stance_clamped = false;
  bool swing_clamped = false;
  std::uint8_t clamped_legs = 0;
  for (int l = 0; l < kLegCount; ++l) {
    const Leg& leg = legs_[static_cast<std::size_t>(l)];
    const bool stance = leg.phase == LegPhase::kStance;
    const IKResult ik =
        solveLegIK(*model_, l, world_to_trunk * (stance ? leg.hold : leg.target), options);
    if (!ik.ok) (stance ? stance_clamped : swing_clamped) = true;
    if (!ik.ok && stance) clamped_legs |= static_cast<std::uint8_t>(1U << l);
    command_.joint_targets[static_cast<std::size_t>(l)] = ik.angles;
  }
  stance_clamped_ = stance_clamped;
  clamped_stance_legs_ = clamped_legs;
  if (stance_clamped) ++unreachable_targets_;
  if (swing_clamped) ++clamped_swing_targets_;
}

}  // namespace foothold
