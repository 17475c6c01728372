#include "foothold/sim/hexapod_simulation.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"
#include "foothold/sim/ode_runtime.hpp"
#include "ode_runtime_internal.hpp"
#include "ode_terrain.hpp"
#include "terrain_contact.hpp"

namespace foothold {

std::string_view toString(SimulationStatus status) noexcept {
  switch (status) {
    case SimulationStatus::kRunning:
      return "running";
    case SimulationStatus::kFellTilt:
      return "fell: tilt";
    case SimulationStatus::kFellTrunkContact:
      return "fell: trunk touched the terrain";
    case SimulationStatus::kLeftTerrain:
      return "left the terrain";
  }
  return "?";
}

namespace {

using sim_detail::BodyContacts;
using sim_detail::ContactSurface;
using sim_detail::OdeTerrain;

// Radius of the capsules used for the links' inertia (they have no collision geometry) [m].
constexpr double kLinkRadius = 0.01;
// dJointAttach(joint, child, parent) makes dJointGetHingeAngle the child's
// rotation relative to the parent about the axis: the kinematics' sign.
constexpr double kHingeSign = 1.0;

Eigen::Vector3d toEigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d rotationFromOde(const dReal* r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      m(i, j) = r[i * 4 + j];
  }
  return m;
}

void rotationToOde(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = j < 3 ? m(i, j) : 0.0;
  }
}

// Frame of a leg segment from `a` to `b` with the pitch axis `pitch`
// (perpendicular to the segment): columns segment, pitch, segment × pitch.
Eigen::Matrix3d segmentFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& pitch) {
  Eigen::Matrix3d f;
  const Eigen::Vector3d x = (b - a).normalized();
  const Eigen::Vector3d y = (pitch - pitch.dot(x) * x).normalized();
  f.col(0) = x;
  f.col(1) = y;
  f.col(2) = x.cross(y);
  return f;
}

struct SegmentPose {
  Eigen::Vector3d start, end;
  Eigen::Matrix3d frame;
};

// The three segments (coxa, femur, tibia) of a leg at `angles`, trunk frame.
std::array<SegmentPose, 3> legSegments(const HexapodModel& model, int leg,
                                       const LegAngles& angles) {
  const LegPose pose = legPose(model, leg, angles);
  return {{
      {pose.coxa_joint, pose.femur_joint,
       segmentFrame(pose.coxa_joint, pose.femur_joint, pose.pitch_axis)},
      {pose.femur_joint, pose.tibia_joint,
       segmentFrame(pose.femur_joint, pose.tibia_joint, pose.pitch_axis)},
      {pose.tibia_joint, pose.foot, segmentFrame(pose.tibia_joint, pose.foot, pose.pitch_axis)},
  }};
}

std::uint32_t odeSeedFrom(std::uint64_t seed) {
  // SplitMix64 finaliser: nearby seeds give unrelated solver streams.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<std::uint32_t>(z ^ (z >> 31));
}

}  // namespace

struct HexapodSimulation::World {
  struct Leg {
    std::array<dBodyID, 3> body{};
    std::array<dJointID, 3> hinge{};
    std::array<double, 3> build_angle{};           // joint angle at which the hinge reads 0 [rad]
    std::array<double, 3> noise{};                 // current reference noise [rad]
    std::array<Eigen::Matrix3d, 3> build_frame{};  // segment frames at the build posture
    std::array<double, 3> length{};                // segment lengths [m]
    dGeomID foot = nullptr;
    Eigen::Vector3d foot_offset = Eigen::Vector3d::Zero();  // in the tibia body frame [m]
    BodyContacts contacts;
  };

  World(const HexapodModel& m, const HeightGrid& grid, const SimulationParams& p, std::uint64_t s)
      : model(m), params(p), seed(s), terrain(grid) {}

  HexapodModel model;
  SimulationParams params;
  std::uint64_t seed;
  OdeTerrain terrain;
  dWorldID world = nullptr;
  std::unique_ptr<sim_detail::WorldThreading> threading;
  dJointGroupID contact_group = nullptr;
  dBodyID trunk = nullptr;
  std::array<Leg, kLegCount> legs{};
  std::vector<dBodyID> all_bodies;
  ContactSurface surface;

  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  std::uint32_t ode_random_state = 0;
  double time = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t next_servo_frame_step = 0;
  std::uint64_t servo_frame_steps = 1;
  SimulationStatus status = SimulationStatus::kRunning;
  RobotSensors sensors;
  SimulationTruth truth;
  std::vector<Eigen::Vector3d> underside_samples;      // trunk frame [m]
  std::array<Eigen::Vector3d, 4> underside_corners{};  // trunk frame [m]

  ~World() {
    threading.reset();
    if (contact_group != nullptr) dJointGroupDestroy(contact_group);
    if (world != nullptr) dWorldDestroy(world);  // destroys bodies and joints
    for (Leg& leg : legs) {
      if (leg.foot != nullptr) dGeomDestroy(leg.foot);
    }
  }

  void build();
  void placeBodies(const Eigen::Isometry3d& trunk_pose,
                   const std::array<LegAngles, kLegCount>& joints);
  void drawServoNoise();
  void applyServos(const RobotCommand& command);
  void refreshState();
  void checkDivergence() const;
  SimulationStatus checkEnd() const;
};

void HexapodSimulation::World::build() {
  world = dWorldCreate();
  threading = std::make_unique<sim_detail::WorldThreading>(world);
  contact_group = dJointGroupCreate(0);
  dWorldSetGravity(world, 0.0, 0.0, -9.81);
  dWorldSetERP(world, params.erp);
  dWorldSetCFM(world, params.cfm);
  dWorldSetQuickStepNumIterations(world, params.solver_iterations);
  dWorldSetQuickStepW(world, params.solver_relaxation);
  dWorldSetAutoDisableFlag(world, 0);
  // No contact may push a foot out faster than this: avoids explosive
  // corrections after a deep penetration [m/s].
  dWorldSetContactMaxCorrectingVel(world, 1.0);
  dWorldSetContactSurfaceLayer(world, 0.0005);

  surface.mu = model.leg().foot.friction;
  surface.soft_erp = params.contact_erp;
  surface.soft_cfm = params.contact_cfm;
  surface.time_step = params.time_step;
  surface.max_contacts = params.max_contacts_per_foot;

  // Trunk: a box at the origin, level.
  const TrunkParams& tp = model.trunk();
  trunk = dBodyCreate(world);
  dMass mass;
  dMassSetBoxTotal(&mass, tp.mass, tp.size.x(), tp.size.y(), tp.size.z());
  dBodySetMass(trunk, &mass);
  all_bodies.push_back(trunk);

  // Legs in the nominal stance at the default trunk height.
  const LegParams& lp = model.leg();
  for (int l = 0; l < kLegCount; ++l) {
    Leg& leg = legs[static_cast<std::size_t>(l)];
    const IKResult ik = solveLegIK(model, l, model.nominalFootInTrunk(l));
    if (!ik.ok) {
      throw InputError("robot: leg " + std::string(legName(l)) +
                       " cannot reach its nominal foothold (" + std::string(toString(ik.reason)) +
                       ")");
    }
    const LegPose pose = legPose(model, l, ik.angles);
    const std::array<SegmentPose, 3> segments = legSegments(model, l, ik.angles);
    const std::array<Eigen::Vector3d, 3> anchors = {pose.coxa_joint, pose.femur_joint,
                                                    pose.tibia_joint};
    const std::array<Eigen::Vector3d, 3> axes = {pose.coxa_axis, pose.pitch_axis, pose.pitch_axis};
    dBodyID parent = trunk;
    for (int j = 0; j < 3; ++j) {
      const SegmentPose& seg = segments[static_cast<std::size_t>(j)];
      const JointParams& jp = lp.joint(j);
      dBodyID body = dBodyCreate(world);
      const Eigen::Vector3d mid = 0.5 * (seg.start + seg.end);
      dBodySetPosition(body, mid.x(), mid.y(), mid.z());
      const double length = (seg.end - seg.start).norm();
      // A capsule along the segment: its inertia in the (identity-oriented)
      // body frame is the z-capsule's rotated onto the segment direction.
      dMassSetCapsuleTotal(&mass, jp.mass, 3, kLinkRadius, std::max(length, 1e-4));
      Eigen::Matrix3d onto_segment;
      onto_segment.col(2) = seg.frame.col(0);
      onto_segment.col(0) = seg.frame.col(1);
      onto_segment.col(1) = seg.frame.col(2);
      dMatrix3 r;
      rotationToOde(onto_segment, r);
      dMassRotate(&mass, r);
      dBodySetMass(body, &mass);
      all_bodies.push_back(body);

      dJointID hinge = dJointCreateHinge(world, nullptr);
      dJointAttach(hinge, body, parent);
      const Eigen::Vector3d& anchor = anchors[static_cast<std::size_t>(j)];
      const Eigen::Vector3d& axis = axes[static_cast<std::size_t>(j)];
      dJointSetHingeAnchor(hinge, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
      const double q0 = ik.angles[j];
      // Stops at the joint limits, in hinge coordinates (0 at the build posture).
      const double lo = kHingeSign * (jp.limits.min - q0);
      const double hi = kHingeSign * (jp.limits.max - q0);
      dJointSetHingeParam(hinge, dParamLoStop, std::min(lo, hi));
      dJointSetHingeParam(hinge, dParamHiStop, std::max(lo, hi));
      dJointSetHingeParam(hinge, dParamFMax, jp.servo.max_torque);
      dJointSetHingeParam(hinge, dParamVel, 0.0);

      leg.body[static_cast<std::size_t>(j)] = body;
      leg.hinge[static_cast<std::size_t>(j)] = hinge;
      leg.build_angle[static_cast<std::size_t>(j)] = q0;
      leg.build_frame[static_cast<std::size_t>(j)] = seg.frame;
      leg.length[static_cast<std::size_t>(j)] = length;
      parent = body;
    }
    // The foot: a sphere on the tibia body, offset to the tibia's tip.
    leg.foot = dCreateSphere(nullptr, lp.foot.radius);
    dGeomSetBody(leg.foot, leg.body[2]);
    const Eigen::Vector3d tibia_mid = 0.5 * (segments[2].start + segments[2].end);
    leg.foot_offset = pose.foot - tibia_mid;
    dGeomSetOffsetPosition(leg.foot, leg.foot_offset.x(), leg.foot_offset.y(), leg.foot_offset.z());
  }

  // Sample points on the trunk's underside for the touch test.
  const int nx =
      std::max(2, static_cast<int>(std::ceil(tp.size.x() / params.trunk_sample_spacing)) + 1);
  const int ny =
      std::max(2, static_cast<int>(std::ceil(tp.size.y() / params.trunk_sample_spacing)) + 1);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      underside_samples.emplace_back(tp.size.x() * (static_cast<double>(i) / (nx - 1) - 0.5),
                                     tp.size.y() * (static_cast<double>(j) / (ny - 1) - 0.5),
                                     -0.5 * tp.size.z());
    }
  }
  for (int k = 0; k < 4; ++k) {
    underside_corners[static_cast<std::size_t>(k)] = Eigen::Vector3d(
        (k & 1 ? 0.5 : -0.5) * tp.size.x(), (k & 2 ? 0.5 : -0.5) * tp.size.y(), -0.5 * tp.size.z());
  }
  servo_frame_steps = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(params.servo_frame_period / params.time_step)));
}

void HexapodSimulation::World::placeBodies(const Eigen::Isometry3d& trunk_pose,
                                           const std::array<LegAngles, kLegCount>& joints) {
  const Eigen::Matrix3d r_trunk = trunk_pose.linear();
  dMatrix3 r;
  rotationToOde(r_trunk, r);
  dBodySetPosition(trunk, trunk_pose.translation().x(), trunk_pose.translation().y(),
                   trunk_pose.translation().z());
  dBodySetRotation(trunk, r);
  for (int l = 0; l < kLegCount; ++l) {
    Leg& leg = legs[static_cast<std::size_t>(l)];
    const std::array<SegmentPose, 3> segments =
        legSegments(model, l, joints[static_cast<std::size_t>(l)]);
    for (int j = 0; j < 3; ++j) {
      const SegmentPose& seg = segments[static_cast<std::size_t>(j)];
      const Eigen::Vector3d mid = trunk_pose * (0.5 * (seg.start + seg.end));
      const Eigen::Matrix3d orientation =
          r_trunk * seg.frame * leg.build_frame[static_cast<std::size_t>(j)].transpose();
      dBodyID body = leg.body[static_cast<std::size_t>(j)];
      dBodySetPosition(body, mid.x(), mid.y(), mid.z());
      rotationToOde(orientation, r);
      dBodySetRotation(body, r);
    }
    leg.contacts.clear();
  }
  for (dBodyID body : all_bodies) {
    dBodySetLinearVel(body, 0.0, 0.0, 0.0);
    dBodySetAngularVel(body, 0.0, 0.0, 0.0);
    dBodySetForce(body, 0.0, 0.0, 0.0);
    dBodySetTorque(body, 0.0, 0.0, 0.0);
  }
}

void HexapodSimulation::World::drawServoNoise() {
  const double sigma = model.servoError().reference_noise;
  for (Leg& leg : legs) {
    for (double& n : leg.noise)
      n = sigma > 0.0 ? sigma * normal(rng) : 0.0;
  }
}

void HexapodSimulation::World::applyServos(const RobotCommand& command) {
  const LegParams& lp = model.leg();
  const double dead_band = model.servoError().dead_band;
  for (int l = 0; l < kLegCount; ++l) {
    Leg& leg = legs[static_cast<std::size_t>(l)];
    const LegAngles& target = command.joint_targets[static_cast<std::size_t>(l)];
    for (int j = 0; j < 3; ++j) {
      const auto js = static_cast<std::size_t>(j);
      const JointParams& jp = lp.joint(j);
      double reference = target[j];
      if (!std::isfinite(reference)) {
        throw InputError("robot command: leg " + std::string(legName(l)) + " joint " +
                         std::to_string(j) + " target is not finite");
      }
      reference = jp.limits.clamp(reference + leg.noise[js]);
      const double angle = truth.joint_angles[static_cast<std::size_t>(l)][j];
      const double error = reference - angle;
      double speed = 0.0;
      if (std::abs(error) > dead_band) {
        speed = std::clamp(jp.servo.gain * error, -jp.servo.max_speed, jp.servo.max_speed);
      }
      dJointSetHingeParam(leg.hinge[js], dParamVel, kHingeSign * speed);
    }
  }
}

void HexapodSimulation::World::refreshState() {
  SimulationTruth& t = truth;
  t.time = time;
  t.trunk_pose.linear() = rotationFromOde(dBodyGetRotation(trunk));
  t.trunk_pose.translation() = toEigen(dBodyGetPosition(trunk));
  const RollPitchYaw rpy = rollPitchYaw(t.trunk_pose.linear());
  t.roll = rpy.roll;
  t.pitch = rpy.pitch;
  t.yaw = rpy.yaw;
  t.trunk_velocity = toEigen(dBodyGetLinearVel(trunk));
  t.trunk_angular_velocity = toEigen(dBodyGetAngularVel(trunk));
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const Leg& leg = legs[ls];
    for (int j = 0; j < 3; ++j) {
      t.joint_angles[ls][j] =
          leg.build_angle[static_cast<std::size_t>(j)] +
          kHingeSign * dJointGetHingeAngle(leg.hinge[static_cast<std::size_t>(j)]);
    }
    dVector3 foot;
    dBodyGetRelPointPos(leg.body[2], leg.foot_offset.x(), leg.foot_offset.y(), leg.foot_offset.z(),
                        foot);
    t.foot_centre[ls] = toEigen(foot);
    t.foot_contact[ls] = leg.contacts.count > 0;
    t.contact_count[ls] = leg.contacts.count;
    t.contact_point[ls] = leg.contacts.count > 0
                              ? leg.contacts.mean_point
                              : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (int k = 0; k < leg.contacts.count; ++k) {
      force += toEigen(leg.contacts.feedback[static_cast<std::size_t>(k)].f1);
    }
    t.contact_force[ls] = force;
    t.contact_slip_velocity[ls].setZero();
    if (leg.contacts.count > 0) {
      const Eigen::Vector3d& p = leg.contacts.mean_point;
      dVector3 v;
      dBodyGetPointVel(leg.body[2], p.x(), p.y(), p.z(), v);
      const Eigen::Vector3d vel = toEigen(v);
      const Eigen::Vector3d& n = leg.contacts.mean_normal;
      t.contact_slip_velocity[ls] = vel - vel.dot(n) * n;
    }
  }

  RobotSensors& s = sensors;
  s.time = time;
  const double imu_sigma = model.imu().angle_noise;
  s.imu_roll = t.roll + (imu_sigma > 0.0 ? imu_sigma * normal(rng) : 0.0);
  s.imu_pitch = t.pitch + (imu_sigma > 0.0 ? imu_sigma * normal(rng) : 0.0);
  s.trunk_pose = poseFromRollPitchYaw(t.trunk_pose.translation(), s.imu_roll, s.imu_pitch, t.yaw);
  s.joint_angles = t.joint_angles;
  s.foot_contact = t.foot_contact;
  s.foot_position = t.foot_centre;
}

void HexapodSimulation::World::checkDivergence() const {
  const Eigen::Vector2d lower = terrain.lower();
  const Eigen::Vector2d upper = terrain.upper();
  for (std::size_t b = 0; b < all_bodies.size(); ++b) {
    const Eigen::Vector3d p = toEigen(dBodyGetPosition(all_bodies[b]));
    const Eigen::Vector3d v = toEigen(dBodyGetLinearVel(all_bodies[b]));
    const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(all_bodies[b]));
    const char* what = nullptr;
    if (!p.allFinite() || !v.allFinite() || !w.allFinite()) {
      what = "non-finite state";
    } else if (v.norm() > params.max_linear_speed) {
      what = "linear speed beyond max_linear_speed";
    } else if (w.norm() > params.max_angular_speed) {
      what = "angular speed beyond max_angular_speed";
    } else if (p.x() < lower.x() - 1.0 || p.x() > upper.x() + 1.0 || p.y() < lower.y() - 1.0 ||
               p.y() > upper.y() + 1.0 || p.z() < terrain.minHeight() - 1.0 ||
               p.z() > terrain.maxHeight() + 2.0) {
      what = "body far outside the terrain";
    }
    if (what != nullptr) {
      throw SimulationError("simulation diverged at t = " + std::to_string(time) + " s: " + what +
                            " (body " + std::to_string(b) + ", position " + std::to_string(p.x()) +
                            ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                            " m, speed " + std::to_string(v.norm()) + " m/s, angular speed " +
                            std::to_string(w.norm()) + " rad/s)");
    }
  }
}

SimulationStatus HexapodSimulation::World::checkEnd() const {
  if (std::abs(truth.roll) > params.fall_angle || std::abs(truth.pitch) > params.fall_angle) {
    return SimulationStatus::kFellTilt;
  }
  const Eigen::Isometry3d& pose = truth.trunk_pose;
  // Cheap test first: the underside's lowest corner above the highest
  // terrain under its footprint cannot touch.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& local : underside_corners) {
    const Eigen::Vector3d p = pose * local;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const bool may_touch =
      lo.z() < terrain.maxHeightIn(lo.head<2>(), hi.head<2>()) + params.trunk_contact_tolerance;
  for (const Eigen::Vector3d& local : underside_samples) {
    if (!may_touch) break;
    const Eigen::Vector3d p = pose * local;
    const double ground = terrain.surfaceHeight(p.head<2>());
    if (std::isfinite(ground) && p.z() < ground + params.trunk_contact_tolerance) {
      return SimulationStatus::kFellTrunkContact;
    }
  }
  if (terrain.distanceToEdge(pose.translation().head<2>()) < params.edge_margin) {
    return SimulationStatus::kLeftTerrain;
  }
  for (const Eigen::Vector3d& foot : truth.foot_centre) {
    if (terrain.distanceToEdge(foot.head<2>()) < params.edge_margin) {
      return SimulationStatus::kLeftTerrain;
    }
  }
  return SimulationStatus::kRunning;
}

HexapodSimulation::HexapodSimulation(const HexapodModel& model, const HeightGrid& terrain,
                                     const SimulationParams& params, std::uint64_t seed) {
  params.validate();
  prepareOdeForThisThread();
  world_ = std::make_unique<World>(model, terrain, params, seed);
  world_->build();
  std::array<LegAngles, kLegCount> joints{};
  for (int l = 0; l < kLegCount; ++l) {
    joints[static_cast<std::size_t>(l)] = solveLegIK(model, l, model.nominalFootInTrunk(l)).angles;
  }
  const Eigen::Vector2d centre = 0.5 * (world_->terrain.lower() + world_->terrain.upper());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << centre.x(), centre.y(),
      world_->terrain.maxHeight() + model.trunkOriginHeight(model.stance().trunk_height);
  place(pose, joints);
}

HexapodSimulation::~HexapodSimulation() = default;

void HexapodSimulation::place(const Eigen::Isometry3d& trunk_in_world,
                              const std::array<LegAngles, kLegCount>& joints) {
  World& w = *world_;
  if (!trunk_in_world.matrix().allFinite()) throw InputError("place: trunk pose is not finite");
  for (int l = 0; l < kLegCount; ++l) {
    const LegAngles& q = joints[static_cast<std::size_t>(l)];
    if (!q.allFinite() || jointsOutOfLimits(w.model, q) != 0) {
      throw InputError("place: leg " + std::string(legName(l)) +
                       " joint angles are outside their limits or not finite");
    }
  }
  w.placeBodies(trunk_in_world, joints);
  dJointGroupEmpty(w.contact_group);
  w.rng.seed(w.seed);
  w.normal.reset();
  w.ode_random_state = odeSeedFrom(w.seed);
  w.time = 0.0;
  w.steps = 0;
  w.next_servo_frame_step = 0;
  w.status = SimulationStatus::kRunning;
  w.refreshState();
}

void HexapodSimulation::step(const RobotCommand& command) {
  World& w = *world_;
  if (w.status != SimulationStatus::kRunning) {
    throw std::logic_error("HexapodSimulation::step after the run ended (" +
                           std::string(toString(w.status)) + ")");
  }
  if (w.steps >= w.next_servo_frame_step) {
    w.drawServoNoise();
    w.next_servo_frame_step = w.steps + w.servo_frame_steps;
  }
  w.applyServos(command);
  const double radius = w.model.leg().foot.radius;
  for (World::Leg& leg : w.legs) {
    // A foot clearly above the highest terrain around it cannot touch:
    // skip ODE's height-field collider (a tenth of the step on rough ground).
    const dReal* c = dGeomGetPosition(leg.foot);
    const Eigen::Vector2d xy(c[0], c[1]);
    const Eigen::Vector2d r(radius, radius);
    if (c[2] - radius > w.terrain.maxHeightIn(xy - r, xy + r) + 1e-3) {
      leg.contacts.count = 0;
      continue;
    }
    sim_detail::collideWithTerrain(w.world, w.contact_group, w.terrain.geom(), leg.foot,
                                   leg.body[2], w.surface, leg.contacts);
  }
  {
    sim_detail::OdeRandomScope random(w.ode_random_state);
    if (w.params.direct_solver) {
      dWorldStep(w.world, w.params.time_step);
    } else {
      dWorldQuickStep(w.world, w.params.time_step);
    }
  }
  for (World::Leg& leg : w.legs)
    sim_detail::recordContactLoads(leg.contacts);
  ++w.steps;
  w.time = static_cast<double>(w.steps) * w.params.time_step;
  w.refreshState();
  dJointGroupEmpty(w.contact_group);
  w.checkDivergence();
  w.status = w.checkEnd();
}

const RobotSensors& HexapodSimulation::sensors() const noexcept {
  return world_->sensors;
}
const SimulationTruth& HexapodSimulation::truth() const noexcept {
  return world_->truth;
}
SimulationStatus HexapodSimulation::status() const noexcept {
  return world_->status;
}
double HexapodSimulation::time() const noexcept {
  return world_->time;
}
std::uint64_t HexapodSimulation::steps() const noexcept {
  return world_->steps;
}
const HexapodModel& HexapodSimulation::model() const noexcept {
  return world_->model;
}
const SimulationParams& HexapodSimulation::params() const noexcept {
  return world_->params;
}
const HeightGrid& HexapodSimulation::terrain() const noexcept {
  return world_->terrain.grid();
}

BodyShapes HexapodSimulation::bodyShapes() const noexcept {
  BodyShapes shapes;
  shapes.trunk_size = world_->model.trunk().size;
  shapes.link_radius = kLinkRadius;
  for (int l = 0; l < kLegCount; ++l) {
    shapes.link_length[static_cast<std::size_t>(l)] =
        world_->legs[static_cast<std::size_t>(l)].length;
  }
  shapes.foot_radius = world_->model.leg().foot.radius;
  return shapes;
}

void HexapodSimulation::bodyPoses(BodyPoses& out) const noexcept {
  out.trunk = world_->truth.trunk_pose;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const World::Leg& leg = world_->legs[ls];
    for (int j = 0; j < 3; ++j) {
      const auto js = static_cast<std::size_t>(j);
      Eigen::Isometry3d& pose = out.links[ls][js];
      // The body frame was identity at the build posture, where the segment
      // frame was build_frame: body rotation × build_frame is the segment
      // frame now (x along the segment).
      pose.linear() = rotationFromOde(dBodyGetRotation(leg.body[js])) * leg.build_frame[js];
      pose.translation() = toEigen(dBodyGetPosition(leg.body[js]));
    }
    out.feet[ls] = world_->truth.foot_centre[ls];
  }
}

std::optional<double> HexapodSimulation::castRayDown(const Eigen::Vector2d& xy,
                                                     double from_z) const {
  const double length = from_z - (world_->terrain.minHeight() - 1.0);
  if (!(length > 0.0) || !xy.allFinite()) return std::nullopt;
  dGeomID ray = dCreateRay(nullptr, length);
  dGeomRaySet(ray, xy.x(), xy.y(), from_z, 0.0, 0.0, -1.0);
  dContactGeom contact;
  const int hits = dCollide(ray, world_->terrain.geom(), 1, &contact, sizeof(dContactGeom));
  dGeomDestroy(ray);
  if (hits <= 0) return std::nullopt;
  return contact.pos[2];
}

double HexapodSimulation::surfaceHeight(const Eigen::Vector2d& xy) const noexcept {
  return world_->terrain.surfaceHeight(xy);
}

double HexapodSimulation::distanceToEdge(const Eigen::Vector2d& xy) const noexcept {
  return world_->terrain.distanceToEdge(xy);
}

}  // namespace foothold
