// The two data-collection protocols of Belter et al. 2010, §V-A, as data.
//
// random: the robot walks a straight path over a fresh random rough terrain
// per trial and puts every foot on a uniformly random reachable cell of its
// 15 × 15 window (the `random` planner); every stance with a slip value is
// one sample.
//
// primitives (docs/design.md "Ground primitives"): every ground primitive, at
// every height and yaw of the protocol, is stamped into flat ground under the
// three feet of one tripod, at the footholds those feet take in their first
// stance of a flat-ground walk (found once by a probe walk with nominal
// footholds); the robot walks the same short path with the random planner, so
// each of those feet lands at a random offset inside its window on the
// primitive, and the slip of that stance is the sample. A configuration is
// (primitive, height, yaw, tripod); trial t runs configuration t mod C, so more
// trials than C repeat the sweep with new random offsets. docs/experiments.md
// has the reasons (two tripods in separate trials: same-side neighbours of the
// two tripods are only 9.5 cm apart, less than two footprints).
//
// families: trial t walks a fresh scene of terrain family t mod F
// (terrain_family.hpp: stepping stones, rubble, pits, slopes, ...) along the
// scene's own path with the random planner, so the data cover every kind of
// ground the terrain-family benchmark knows, from scene seeds that benchmark
// never uses. Its samples also label failures: a stance whose search found
// no supported foothold, and every stance that touched down within
// fall_window before a fall, get the slip label failure_slip (a documented
// cost above any measured slip), so that a learner sees what a walk lost.
//
// The protocol is plain data with a canonical JSON description: two sample
// files are parts of the same experiment exactly when their descriptions are
// equal (merge refuses anything else).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/control/gait_params.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/baseline_planners.hpp"
#include "foothold/terrain/ground_primitive.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold {

/// How the robot collects slip samples.
enum class CollectionStrategy { kRandom, kPrimitives, kFamilies };

/// "random" / "primitives" / "families".
[[nodiscard]] std::string_view toString(CollectionStrategy strategy) noexcept;
/// Parses "random" / "primitives" / "families"; InputError naming the text otherwise.
[[nodiscard]] CollectionStrategy parseCollectionStrategy(std::string_view text);

/// The random-terrain strategy.
struct RandomStrategyParams {
  /// The rough field of every trial (a fresh seed per trial); the defaults are
  /// those of `foothold terrain --kind rough` (3 cm peak to peak).
  RoughTerrainParams rough;
  /// Terrain extent (W, H) [m]; default 2 × 2 (that of `--kind rough`, so a
  /// trial can be replayed with `foothold walk --kind rough --terrain-seed`).
  Eigen::Vector2d terrain_size{2.0, 2.0};
  /// Length of the straight walk of a trial [m], (0, 1.5]; default 0.5.
  double distance = 0.5;
};

/// The ground-primitive strategy.
struct PrimitiveStrategyParams {
  /// Primitives swept (default all seven, in kGroundPrimitives order).
  std::vector<PrimitiveKind> kinds{kGroundPrimitives.begin(), kGroundPrimitives.end()};
  /// Heights swept [m], each in [0, 0.04]; default 0, 1, 2, 3, 4 cm.
  std::vector<double> heights{0.0, 0.01, 0.02, 0.03, 0.04};
  /// Yaws swept [deg]; default 0, 45, …, 315.
  std::vector<double> yaws_deg{0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0};
  /// Radius of the region each stamped primitive changes [m], (0, 0.065];
  /// default 0.06: the 15 × 15 window (half-diagonal 5 cm) plus the ring
  /// K1..K3 read, and less than half the 13.5 cm between neighbouring feet
  /// of one side.
  double footprint_radius = kDefaultFootprintRadius;
  /// Extent of the flat ground (W, H) [m]; default 0.8 × 0.8.
  Eigen::Vector2d terrain_size{0.8, 0.8};
  /// Length of the straight walk of a trial [m], (0, 0.5]; default 0.08: two
  /// body steps, the shortest walk in which both tripods complete a stance
  /// that carried the trunk forward.
  double distance = 0.08;

  /// Configurations of one sweep: kinds × heights × yaws × 2 tripods.
  [[nodiscard]] std::size_t configurationCount() const noexcept;
};

/// The terrain-family strategy.
struct FamilyStrategyParams {
  /// Families walked, trial t walking families[t mod size] (default all, in
  /// kAllTerrainFamilies order).
  std::vector<TerrainFamily> families{kAllTerrainFamilies.begin(), kAllTerrainFamilies.end()};
  /// Slip label of a failed stance [-], (0, 100]; default 1.0, above every
  /// slip the random planner measured on rough ground (at most 0.64).
  double failure_slip = 1.0;
  /// A stance that touched down at most this long before a fall is a
  /// failure [s], [0, 10]; default 1.0, one gait cycle.
  double fall_window = 1.0;
};

/// The family of trial `trial` (families[trial mod size]).
[[nodiscard]] TerrainFamily familyOfTrial(const FamilyStrategyParams& params, std::size_t trial);

/// One configuration of the primitive sweep.
struct PrimitiveConfiguration {
  PrimitiveKind kind = PrimitiveKind::kFlat;
  double height = 0.0;    ///< [m]
  double yaw_deg = 0.0;   ///< [deg]
  int tripod = 0;         ///< 0 or 1 (kTripodGroups)
  std::size_t sweep = 0;  ///< which repetition of the sweep (trial / configurationCount)
};

/// The configuration of `trial`: trial mod C, in the order kind (slowest),
/// height, yaw, tripod (fastest).
[[nodiscard]] PrimitiveConfiguration primitiveConfiguration(const PrimitiveStrategyParams& params,
                                                            std::size_t trial);

/// A whole collection experiment.
struct CollectionProtocol {
  CollectionStrategy strategy = CollectionStrategy::kRandom;
  /// Base seed: every trial's seeds derive from (seed, trial) only.
  std::uint64_t seed = 1;
  /// Number of trials; 0 = the default (random: 100; primitives: one sweep;
  /// families: 10 per family).
  std::size_t trials = 0;
  RandomStrategyParams random;
  PrimitiveStrategyParams primitives;
  FamilyStrategyParams families;
  /// The random planner's window and certainty tests (default 15 × 15).
  RandomPlannerParams planner;
  /// Families strategy: the slip model that chooses the footholds instead of
  /// the random planner (the learned planner with its default parameters and
  /// the random planner's window), so that a model's own choices are
  /// measured and a model trained again on them learns where it was wrong
  /// (`foothold train --policy-rounds`); nullptr: the random planner.
  std::shared_ptr<const SlipModel> policy;
  /// The gait every walk uses (nullopt: the built-in default), and the name
  /// the description gives it (the digest of its file's text, say), so that a
  /// collection walked with another gait is never taken for this one.
  std::optional<GaitParams> gait;
  std::string gait_name;

  /// Trials the protocol runs (resolves trials = 0).
  [[nodiscard]] std::size_t trialCount() const noexcept;
  /// InputError naming the field when a value is out of range.
  void validate() const;
};

/// The protocol of `strategy` with its defaults; `quick` shrinks it for the
/// ten-minute reproduction (random: 24 trials of 0.4 m; primitives: heights
/// 0, 2, 4 cm and yaws 0, 90, 180, 270°; families: 2 per family).
[[nodiscard]] CollectionProtocol defaultCollectionProtocol(CollectionStrategy strategy,
                                                           bool quick = false);

/// Canonical one-line JSON description of the protocol (every parameter that
/// changes the samples, and the foothold version).
[[nodiscard]] std::string protocolDescription(const CollectionProtocol& protocol);

}  // namespace foothold
