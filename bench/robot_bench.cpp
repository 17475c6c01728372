// Cost of the leg kinematics, per leg and per call: the foothold selector
// calls the reachability test for every cell of a 15 × 15 window per leg and
// step, the controller calls IK for every leg every control tick.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "foothold/robot/hexapod_model.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace {

using foothold::HexapodModel;
using foothold::LegAngles;

constexpr std::uint64_t kSeed = 7;
constexpr std::size_t kInputs = 1024;  // cycled through, so branch predictors see variety

std::vector<LegAngles> randomAngles(const HexapodModel& model) {
  std::mt19937_64 rng(kSeed);
  std::vector<LegAngles> angles(kInputs);
  for (LegAngles& a : angles) {
    for (int joint = 0; joint < 3; ++joint) {
      const foothold::JointLimits& limits = model.leg().joint(joint).limits;
      a[joint] = std::uniform_real_distribution<double>(limits.min, limits.max)(rng);
    }
  }
  return angles;
}

void BM_LegFK(benchmark::State& state) {
  const HexapodModel model;
  const int leg = static_cast<int>(state.range(0));
  const std::vector<LegAngles> angles = randomAngles(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foothold::legFK(model, leg, angles[i++ % kInputs]));
  }
}
BENCHMARK(BM_LegFK)->DenseRange(0, 5);

void BM_LegPose(benchmark::State& state) {
  const HexapodModel model;
  const std::vector<LegAngles> angles = randomAngles(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foothold::legPose(model, foothold::kLegLM, angles[i++ % kInputs]));
  }
}
BENCHMARK(BM_LegPose);

/// IK of targets reachable by construction (FK of angles within limits).
void BM_LegIK(benchmark::State& state) {
  const HexapodModel model;
  const int leg = static_cast<int>(state.range(0));
  std::vector<Eigen::Vector3d> targets;
  for (const LegAngles& a : randomAngles(model))
    targets.push_back(foothold::legFK(model, leg, a));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foothold::solveLegIK(model, leg, targets[i++ % kInputs]));
  }
}
BENCHMARK(BM_LegIK)->DenseRange(0, 5);

/// IK of targets spread over a box around the mount, most of them out of
/// reach or out of limits: the worst case, which tries both coxa solutions.
void BM_LegIKMostlyUnreachable(benchmark::State& state) {
  const HexapodModel model;
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  std::vector<Eigen::Vector3d> targets(kInputs);
  for (Eigen::Vector3d& t : targets)
    t = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(foothold::solveLegIK(model, foothold::kLegLF, targets[i++ % kInputs]));
  }
}
BENCHMARK(BM_LegIKMostlyUnreachable);

/// The selector's predicate over a 15 × 15 window of 5 mm cells around the
/// nominal foothold, trunk tilted: one iteration = 225 queries.
void BM_FootholdWindow(benchmark::State& state) {
  const HexapodModel model;
  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  trunk.translate(Eigen::Vector3d(0.5, 0.2, model.trunkOriginHeight(0.04)));
  trunk.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  const int leg = foothold::kLegRF;
  Eigen::Vector3d centre = trunk * model.nominalFootInTrunk(leg);
  centre.z() -= model.leg().foot.radius;
  for (auto _ : state) {
    int reachable = 0;
    for (int row = -7; row <= 7; ++row) {
      for (int col = -7; col <= 7; ++col) {
        const Eigen::Vector3d cell = centre + Eigen::Vector3d(0.005 * col, 0.005 * row, 0.0);
        reachable += foothold::isFootholdReachable(model, leg, trunk, cell) ? 1 : 0;
      }
    }
    benchmark::DoNotOptimize(reachable);
  }
  state.SetItemsProcessed(state.iterations() * 225);
}
BENCHMARK(BM_FootholdWindow);

}  // namespace

BENCHMARK_MAIN();
