#include "foothold/robot/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr std::uint64_t kSeed = 20100503;  // one seed for every random test here
constexpr double kTolerance = 1e-9;        // angle [rad] and position [m] round trips
constexpr int kSamplesPerLeg = 2000;

LegAngles randomAnglesWithinLimits(const HexapodModel& model, std::mt19937_64& rng) {
  LegAngles angles;
  for (int joint = 0; joint < 3; ++joint) {
    const JointLimits& limits = model.leg().joint(joint).limits;
    angles[joint] = std::uniform_real_distribution<double>(limits.min, limits.max)(rng);
  }
  return angles;
}

double angleError(const LegAngles& a, const LegAngles& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(LegKinematics, IkOfFkRecoversRandomAnglesOverTheWorkspace) {
  const HexapodModel model;
  std::mt19937_64 rng(kSeed);
  for (int leg = 0; leg < kLegCount; ++leg) {
    double worst = 0.0;
    for (int sample = 0; sample < kSamplesPerLeg; ++sample) {
      const LegAngles angles = randomAnglesWithinLimits(model, rng);
      const IKResult ik = solveLegIK(model, leg, legFK(model, leg, angles));
      ASSERT_TRUE(ik.ok) << legName(leg) << " angles " << angles.transpose() << ": "
                         << toString(ik.reason);
      EXPECT_EQ(ik.joints_out_of_limits, 0);
      EXPECT_FALSE(ik.clamped);
      worst = std::max(worst, angleError(ik.angles, angles));
    }
    EXPECT_LT(worst, kTolerance) << legName(leg);
  }
}

TEST(LegKinematics, FkOfIkReachesReachableTargets) {
  const HexapodModel model;
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (int leg = 0; leg < kLegCount; ++leg) {
    int reachable = 0;
    for (int sample = 0; sample < kSamplesPerLeg; ++sample) {
      const Eigen::Vector3d target =
          model.mount(leg).position + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
      const IKResult ik = solveLegIK(model, leg, target);
      if (!ik.ok) continue;
      ++reachable;
      EXPECT_LT((legFK(model, leg, ik.angles) - target).norm(), kTolerance);
      EXPECT_EQ(jointsOutOfLimits(model, ik.angles), 0);
    }
    // The box is much larger than the workspace, but a fair share is reachable.
    EXPECT_GT(reachable, kSamplesPerLeg / 25) << legName(leg);
    EXPECT_LT(reachable, kSamplesPerLeg) << legName(leg);
  }
}

/// Which side of the femur-axis → foot line the knee is on, seen in the leg
/// plane with the leg's outward direction to the right and z up: > 0 means
/// counter-clockwise (above the line for a foot outward of the femur axis).
double kneeSide(const HexapodModel& model, int leg, const LegAngles& angles) {
  const LegPose pose = legPose(model, leg, angles);
  const Eigen::Vector3d outward = (pose.femur_joint - pose.coxa_joint).normalized();
  const Eigen::Vector3d foot = pose.foot - pose.femur_joint;
  const Eigen::Vector3d knee = pose.tibia_joint - pose.femur_joint;
  return foot.dot(outward) * knee.z() - foot.z() * knee.dot(outward);
}

TEST(LegKinematics, KneeDownIsTheOtherPlanarSolution) {
  // Widen the tibia range so both planar solutions are legal.
  HexapodParams params;
  params.leg.tibia.limits = {-170.0 * kRadiansPerDegree, 170.0 * kRadiansPerDegree};
  const HexapodModel model(params);
  std::mt19937_64 rng(kSeed + 2);
  std::uniform_real_distribution<double> femur(-0.3, 1.5);
  std::uniform_real_distribution<double> tibia(0.2, 2.8);
  std::uniform_real_distribution<double> coxa(-0.8, 0.8);
  for (int sample = 0; sample < 500; ++sample) {
    const int leg = sample % kLegCount;
    const LegAngles knee_down(coxa(rng), femur(rng), tibia(rng));
    const Eigen::Vector3d foot = legFK(model, leg, knee_down);
    const IKResult down = solveLegIK(model, leg, foot, {KneeBend::kDown, false});
    ASSERT_TRUE(down.ok) << toString(down.reason);
    EXPECT_LT(angleError(down.angles, knee_down), kTolerance);
    EXPECT_LT(kneeSide(model, leg, down.angles), 0.0);
    // Knee-up reaches the same foot with the opposite tibia angle, the knee on
    // the other side of the femur-axis–foot line.
    const IKResult up = solveLegIK(model, leg, foot);
    if (!up.ok) continue;  // its femur may leave the femur limits
    EXPECT_NEAR(up.angles[kJointTibia], -knee_down[kJointTibia], kTolerance);
    EXPECT_LT((legFK(model, leg, up.angles) - foot).norm(), kTolerance);
    EXPECT_GT(kneeSide(model, leg, up.angles), 0.0);
  }
  // With Ragno's limits, knee-down is always out of the tibia range.
  const HexapodModel ragno;
  const IKResult down =
      solveLegIK(ragno, kLegLM, ragno.nominalFootInTrunk(kLegLM), {KneeBend::kDown, false});
  EXPECT_FALSE(down.ok);
  EXPECT_TRUE(down.joints_out_of_limits & (1u << kJointTibia)) << toString(down.reason);
  // ... and the default knee-up stance has the knee above the hip-foot line.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const IKResult up = solveLegIK(ragno, leg, ragno.nominalFootInTrunk(leg));
    const LegPose pose = legPose(ragno, leg, up.angles);
    const Eigen::Vector3d hip_to_foot = pose.foot - pose.femur_joint;
    const double t =
        (pose.tibia_joint - pose.femur_joint).dot(hip_to_foot) / hip_to_foot.squaredNorm();
    EXPECT_GT(pose.tibia_joint.z(), pose.femur_joint.z() + t * hip_to_foot.z()) << legName(leg);
    EXPECT_GT(up.angles[kJointFemur], 0.0) << legName(leg);                           // femur up
    EXPECT_LT(up.angles[kJointFemur] + up.angles[kJointTibia], 0.0) << legName(leg);  // tibia down
  }
}

TEST(LegKinematics, LegPoseIsConsistentWithFkSegmentsAndAxes) {
  const HexapodModel model;
  const LegParams& geometry = model.leg();
  std::mt19937_64 rng(kSeed + 3);
  constexpr double kStep = 1e-6;
  for (int sample = 0; sample < 300; ++sample) {
    const int leg = sample % kLegCount;
    const LegAngles angles = randomAnglesWithinLimits(model, rng);
    const LegPose pose = legPose(model, leg, angles);
    EXPECT_LT((pose.foot - legFK(model, leg, angles)).norm(), 1e-12);
    EXPECT_LT((pose.coxa_joint - model.mount(leg).position).norm(), 1e-15);
    EXPECT_NEAR((pose.femur_joint - pose.coxa_joint).norm(), geometry.coxa.length, 1e-12);
    EXPECT_NEAR(pose.femur_joint.z(), pose.coxa_joint.z(), 1e-15);  // horizontal coxa
    EXPECT_NEAR((pose.tibia_joint - pose.femur_joint).norm(), geometry.femur.length, 1e-12);
    EXPECT_NEAR((pose.foot - pose.tibia_joint).norm(), geometry.tibia.length, 1e-12);
    EXPECT_NEAR(pose.pitch_axis.norm(), 1.0, 1e-12);
    EXPECT_NEAR(pose.coxa_axis.norm(), 1.0, 1e-12);
    EXPECT_NEAR(pose.pitch_axis.z(), 0.0, 1e-15);
    // The whole leg lies in the vertical plane normal to the pitch axis.
    EXPECT_NEAR((pose.foot - pose.coxa_joint).dot(pose.pitch_axis), 0.0, 1e-12);
    // Each joint turns the foot about its documented axis through its joint:
    // d foot / d q_j = axis_j × (foot − joint_j), checked by central differences.
    const Eigen::Vector3d axes[3] = {pose.coxa_axis, pose.pitch_axis, pose.pitch_axis};
    const Eigen::Vector3d joints[3] = {pose.coxa_joint, pose.femur_joint, pose.tibia_joint};
    for (int joint = 0; joint < 3; ++joint) {
      LegAngles plus = angles;
      LegAngles minus = angles;
      plus[joint] += kStep;
      minus[joint] -= kStep;
      const Eigen::Vector3d numeric =
          (legFK(model, leg, plus) - legFK(model, leg, minus)) / (2.0 * kStep);
      const Eigen::Vector3d analytic = axes[joint].cross(pose.foot - joints[joint]);
      EXPECT_LT((numeric - analytic).norm(), 1e-7) << legName(leg) << " joint " << joint;
    }
  }
}

TEST(LegKinematics, ZeroPositionsAndSigns) {
  const HexapodModel model;
  const LegParams& geometry = model.leg();
  const double full = geometry.coxa.length + geometry.femur.length + geometry.tibia.length;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegMount& mount = model.mount(leg);
    // All zero: the leg stretched out horizontally along its mount yaw.
    const Eigen::Vector3d zero = legFK(model, leg, LegAngles::Zero());
    const Eigen::Vector3d expected =
        mount.position + full * Eigen::Vector3d(std::cos(mount.yaw), std::sin(mount.yaw), 0.0);
    EXPECT_LT((zero - expected).norm(), 1e-15) << legName(leg);
    // Positive coxa swings the foot forward on both sides; positive femur and
    // tibia raise it.
    const double small = 0.1;
    EXPECT_GT(legFK(model, leg, LegAngles(small, 0, 0)).x(), zero.x()) << legName(leg);
    EXPECT_GT(legFK(model, leg, LegAngles(0, small, 0)).z(), zero.z()) << legName(leg);
    EXPECT_GT(legFK(model, leg, LegAngles(0, 0, small)).z(), zero.z()) << legName(leg);
    // Femur and tibia both at 90° apart: tibia vertical down below a horizontal femur.
    const LegPose bent = legPose(model, leg, LegAngles(0, 0, -std::numbers::pi / 2));
    EXPECT_NEAR(bent.foot.z(), mount.position.z() - geometry.tibia.length, 1e-15);
    EXPECT_LT((bent.foot.head<2>() - bent.tibia_joint.head<2>()).norm(), 1e-15);
  }
}

TEST(LegKinematics, MirrorLegsHaveEqualAnglesInMirrorPostures) {
  const HexapodModel model;
  const Eigen::Vector3d mirror(1.0, -1.0, 1.0);
  std::mt19937_64 rng(kSeed + 4);
  for (int leg = 0; leg < 3; ++leg) {
    const int other = mirrorLeg(leg);
    EXPECT_LT((model.mount(other).position - model.mount(leg).position.cwiseProduct(mirror)).norm(),
              1e-15);
    EXPECT_NEAR(model.mount(other).yaw, -model.mount(leg).yaw, 1e-15);
    EXPECT_LT((model.nominalFootInTrunk(other) - model.nominalFootInTrunk(leg).cwiseProduct(mirror))
                  .norm(),
              1e-15);
    for (int sample = 0; sample < 200; ++sample) {
      const LegAngles angles = randomAnglesWithinLimits(model, rng);
      const Eigen::Vector3d left = legFK(model, leg, angles);
      const Eigen::Vector3d right = legFK(model, other, angles);
      EXPECT_LT((right - left.cwiseProduct(mirror)).norm(), 1e-12);
      const IKResult ik = solveLegIK(model, other, left.cwiseProduct(mirror));
      ASSERT_TRUE(ik.ok);
      EXPECT_LT(angleError(ik.angles, angles), kTolerance);
    }
  }
}

TEST(LegKinematics, UnreachableTargetsReportWhy) {
  const HexapodModel model;
  const LegParams& geometry = model.leg();
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegMount& mount = model.mount(leg);
    const Eigen::Vector3d outward(std::cos(mount.yaw), std::sin(mount.yaw), 0.0);
    const Eigen::Vector3d femur_axis = mount.position + geometry.coxa.length * outward;

    // Beyond femur + tibia from the femur axis.
    const IKResult far = solveLegIK(
        model, leg, femur_axis + (geometry.femur.length + geometry.tibia.length + 1e-6) * outward);
    EXPECT_FALSE(far.ok);
    EXPECT_EQ(far.reason, IKStatus::kTooFar);
    EXPECT_TRUE(far.angles.array().isNaN().all());

    // Inside |tibia − femur| of the femur axis.
    const double inner = geometry.tibia.length - geometry.femur.length;
    const IKResult close =
        solveLegIK(model, leg, femur_axis + Eigen::Vector3d(0.0, 0.0, -0.5 * inner));
    EXPECT_FALSE(close.ok);
    EXPECT_EQ(close.reason, IKStatus::kTooClose);

    // Geometrically reachable but outside one joint's range: targets made by
    // FK from angles just beyond each limit.
    const LegAngles nominal = solveLegIK(model, leg, model.nominalFootInTrunk(leg)).angles;
    struct Case {
      int joint;
      double angle;
      IKStatus expected;
    };
    const Case cases[] = {
        {kJointCoxa, geometry.coxa.limits.max + 5 * kRadiansPerDegree, IKStatus::kCoxaLimit},
        {kJointCoxa, geometry.coxa.limits.min - 5 * kRadiansPerDegree, IKStatus::kCoxaLimit},
        {kJointFemur, geometry.femur.limits.min - 5 * kRadiansPerDegree, IKStatus::kFemurLimit},
        {kJointTibia, geometry.tibia.limits.max + 5 * kRadiansPerDegree, IKStatus::kTibiaLimit},
        {kJointTibia, geometry.tibia.limits.min - 5 * kRadiansPerDegree, IKStatus::kTibiaLimit},
    };
    for (const Case& c : cases) {
      LegAngles angles = nominal;
      angles[c.joint] = c.angle;
      const IKResult ik = solveLegIK(model, leg, legFK(model, leg, angles));
      EXPECT_FALSE(ik.ok);
      EXPECT_EQ(ik.reason, c.expected)
          << legName(leg) << " joint " << c.joint << ": " << toString(ik.reason);
      EXPECT_EQ(ik.joints_out_of_limits, 1u << c.joint);
      // Without clamping, the exact (out-of-range) solution is returned.
      EXPECT_LT(angleError(ik.angles, angles), kTolerance);
      EXPECT_FALSE(ik.clamped);
    }
  }
}

TEST(LegKinematics, SeveralViolationsReportTheFirstAndFlagAll) {
  const HexapodModel model;
  LegAngles angles = solveLegIK(model, kLegRF, model.nominalFootInTrunk(kLegRF)).angles;
  angles[kJointCoxa] = 70 * kRadiansPerDegree;
  angles[kJointTibia] = -15 * kRadiansPerDegree;
  const IKResult ik = solveLegIK(model, kLegRF, legFK(model, kLegRF, angles));
  EXPECT_EQ(ik.reason, IKStatus::kCoxaLimit);
  EXPECT_EQ(ik.joints_out_of_limits, (1u << kJointCoxa) | (1u << kJointTibia));
  EXPECT_EQ(jointsOutOfLimits(model, ik.angles), ik.joints_out_of_limits);
}

TEST(LegKinematics, ClampingGivesAnglesWithinLimits) {
  const HexapodModel model;
  const IKOptions clamp{KneeBend::kUp, true};
  std::mt19937_64 rng(kSeed + 5);
  std::uniform_real_distribution<double> offset(-0.4, 0.4);
  int clamped = 0;
  for (int sample = 0; sample < 1000; ++sample) {
    const int leg = sample % kLegCount;
    const Eigen::Vector3d target =
        model.mount(leg).position + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const IKResult plain = solveLegIK(model, leg, target);
    const IKResult ik = solveLegIK(model, leg, target, clamp);
    EXPECT_EQ(ik.ok, plain.ok);
    EXPECT_EQ(ik.reason, plain.reason);
    EXPECT_TRUE(ik.angles.allFinite());
    EXPECT_EQ(jointsOutOfLimits(model, ik.angles), 0);
    EXPECT_EQ(ik.clamped, !plain.ok);
    if (plain.ok) {
      EXPECT_LT(angleError(ik.angles, plain.angles), 1e-15);
    }
    clamped += ik.clamped ? 1 : 0;
  }
  EXPECT_GT(clamped, 100);
  // A target straight out beyond reach: the leg is stretched as far as the
  // tibia allows, pointing at it.
  const LegMount& mount = model.mount(kLegLM);
  const Eigen::Vector3d far = mount.position + Eigen::Vector3d(0.0, 0.5, 0.0);
  const IKResult ik = solveLegIK(model, kLegLM, far, clamp);
  EXPECT_EQ(ik.reason, IKStatus::kTooFar);
  EXPECT_NEAR(ik.angles[kJointCoxa], 0.0, 1e-15);
  EXPECT_NEAR(ik.angles[kJointTibia], model.leg().tibia.limits.max, 1e-15);
  EXPECT_EQ(clampToJointLimits(model, LegAngles(2.0, -2.0, 0.0)),
            LegAngles(model.leg().coxa.limits.max, model.leg().femur.limits.min,
                      model.leg().tibia.limits.max));
}

TEST(LegKinematics, BadInputsAreReportedNotCrashed) {
  const HexapodModel model;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const IKResult ik = solveLegIK(model, kLegLF, Eigen::Vector3d(0.1, nan, 0.0));
  EXPECT_FALSE(ik.ok);
  EXPECT_EQ(ik.reason, IKStatus::kNonFiniteTarget);
  const IKResult clamped =
      solveLegIK(model, kLegLF, Eigen::Vector3d::Constant(INFINITY), {KneeBend::kUp, true});
  EXPECT_EQ(clamped.reason, IKStatus::kNonFiniteTarget);
  EXPECT_EQ(jointsOutOfLimits(model, LegAngles(nan, 0.0, -1.0)), 1u << kJointCoxa);
  EXPECT_THROW((void)solveLegIK(model, 6, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW((void)legFK(model, -1, LegAngles::Zero()), InputError);
  EXPECT_THROW((void)legPose(model, 7, LegAngles::Zero()), InputError);
  Eigen::Isometry3d broken = Eigen::Isometry3d::Identity();
  broken.translation().x() = nan;
  EXPECT_EQ(solveLegIKForFoothold(model, kLegLF, broken, Eigen::Vector3d::Zero()).reason,
            IKStatus::kNonFiniteTarget);
  EXPECT_EQ(toString(IKStatus::kFemurLimit), "femur limit");
}

// ---- The reachability predicate and the height range of the paper's §III ----

/// Trunk level over flat ground (z = 0) at `trunk_height` clearance, placed
/// and turned arbitrarily in the plane.
Eigen::Isometry3d levelTrunk(const HexapodModel& model, double trunk_height) {
  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  trunk.translate(Eigen::Vector3d(1.3, -0.7, model.trunkOriginHeight(trunk_height)));
  trunk.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()));
  return trunk;
}

/// The nominal foothold of `leg` on flat ground, in the world.
Eigen::Vector3d nominalFoothold(const HexapodModel& model, const Eigen::Isometry3d& trunk, int leg,
                                double trunk_height) {
  Eigen::Vector3d foothold = trunk * model.nominalFootInTrunk(leg, trunk_height);
  foothold.z() -= model.leg().foot.radius;
  return foothold;
}

bool nominalStanceReachable(const HexapodModel& model, double trunk_height) {
  const Eigen::Isometry3d trunk = levelTrunk(model, trunk_height);
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (!isFootholdReachable(model, leg, trunk, nominalFoothold(model, trunk, leg, trunk_height)))
      return false;
  }
  return true;
}

/// Area of flat ground under a level trunk that the foot of `leg` can reach [m²].
double reachableGroundArea(const HexapodModel& model, int leg, double trunk_height) {
  constexpr double kCell = 0.006;
  const LegParams& geometry = model.leg();
  // No foot gets farther from its coxa axis than the stretched leg.
  const double reach = geometry.coxa.length + geometry.femur.length + geometry.tibia.length;
  const Eigen::Isometry3d trunk = levelTrunk(model, trunk_height);
  const Eigen::Vector3d centre = trunk * model.mount(leg).position;
  int cells = 0;
  for (double dx = -reach; dx <= reach; dx += kCell) {
    for (double dy = -reach; dy <= reach; dy += kCell) {
      const Eigen::Vector3d foothold(centre.x() + dx, centre.y() + dy, 0.0);
      cells += isFootholdReachable(model, leg, trunk, foothold) ? 1 : 0;
    }
  }
  return cells * kCell * kCell;
}

TEST(LegReachability, WorldTargetIsSolvedInTheTrunkFrame) {
  const HexapodModel model;
  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  trunk.translate(Eigen::Vector3d(0.4, 0.2, 0.3));
  trunk.rotate(Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitX()));
  for (int leg = 0; leg < kLegCount; ++leg) {
    const Eigen::Vector3d foot_in_trunk = model.nominalFootInTrunk(leg);
    Eigen::Vector3d foothold = trunk * foot_in_trunk;
    foothold.z() -= model.leg().foot.radius;
    const IKResult world = solveLegIKForFoothold(model, leg, trunk, foothold);
    const IKResult local = solveLegIK(model, leg, foot_in_trunk);
    ASSERT_TRUE(world.ok) << legName(leg);
    EXPECT_LT(angleError(world.angles, local.angles), kTolerance);
    EXPECT_LT(
        (footCentreOverFoothold(model, foothold) - trunk * legFK(model, leg, world.angles)).norm(),
        kTolerance);
    // Half a metre away is out of reach.
    EXPECT_EQ(
        solveLegIKForFoothold(model, leg, trunk, foothold + Eigen::Vector3d(0.5, 0, 0)).reason,
        IKStatus::kTooFar);
  }
}

TEST(LegReachability, NominalStanceReachesTheGroundAtWalkingHeights) {
  const HexapodModel model;
  // Belter et al. 2010, §III: Ragno walks with its trunk 15 to about 70 mm above the ground.
  for (double height : {0.015, 0.04, 0.07}) {
    EXPECT_TRUE(nominalStanceReachable(model, height)) << "trunk height " << height;
  }
  // Walking needs a stroke, not a single point: at every walking height each
  // foot can move 2 cm fore and aft of its nominal foothold.
  for (double height : {0.015, 0.04, 0.07}) {
    const Eigen::Isometry3d trunk = levelTrunk(model, height);
    const Eigen::Vector3d forward = trunk.linear() * Eigen::Vector3d::UnitX();
    for (int leg = 0; leg < kLegCount; ++leg) {
      const Eigen::Vector3d nominal = nominalFoothold(model, trunk, leg, height);
      for (double stroke : {-0.02, -0.01, 0.01, 0.02}) {
        EXPECT_TRUE(isFootholdReachable(model, leg, trunk, nominal + stroke * forward))
            << legName(leg) << " at height " << height << ", stroke " << stroke;
      }
    }
  }
}

TEST(LegReachability, WorkspaceEndsNearTwelveCentimetres) {
  const HexapodModel model;
  // Highest trunk at which the whole nominal stance still reaches the ground.
  double low = 0.07;
  double high = 0.3;
  ASSERT_TRUE(nominalStanceReachable(model, low));
  ASSERT_FALSE(nominalStanceReachable(model, high));
  while (high - low > 1e-5) {
    const double mid = 0.5 * (low + high);
    (nominalStanceReachable(model, mid) ? low : high) = mid;
  }
  // Belter et al. 2010, §III: "the maximal height of the trunk is 120 mm, [...] the end of
  // robot's workspace and the horizontal movement is not possible".
  EXPECT_NEAR(low, 0.12, 0.005);
  // Left legs only: the right ones are their mirror images (tested above).
  for (int leg : {kLegLF, kLegLM, kLegLR}) {
    const double walking = reachableGroundArea(model, leg, 0.04);
    const double at_edge = reachableGroundArea(model, leg, 0.12);
    EXPECT_GT(walking, 0.02) << legName(leg);            // a few hundred cm² at walking height
    EXPECT_GT(at_edge, 0.0) << legName(leg);             // 12 cm is still (just) reachable...
    EXPECT_LT(at_edge, 0.25 * walking) << legName(leg);  // ...but the workspace has collapsed
    EXPECT_EQ(reachableGroundArea(model, leg, low + 0.003), 0.0) << legName(leg);  // and ends
  }
}

}  // namespace
}  // namespace foothold
