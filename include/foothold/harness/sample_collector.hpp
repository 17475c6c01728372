// One trial of a collection protocol: a simulated walk turned into slip samples.
//
// A SampleCollector holds a validated protocol and what every trial shares
// (the flat ground and, for the primitive strategy, the footholds of the
// probe walk); run(t) is a pure function of the protocol and t, safe to call
// from many threads at once. A trial's samples are CSV records of the
// collector's columns — K1,K2,K3,K4,slip first (sample_set.hpp), then
// descriptive columns that say where each sample came from, so that any
// trial can be replayed, and last the terrain descriptors of the cell
// (terrain_descriptors.hpp) for learners beyond K1..K4 (docs/experiments.md
// lists them).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/grid/grid.hpp"
#include "foothold/harness/collection_protocol.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/robot/leg_id.hpp"

namespace foothold {

/// The samples of one trial.
struct TrialSamples {
  std::size_t trial = 0;
  /// CSV records (no line break), in the order of the walk's stances.
  std::vector<std::string> rows;
  /// Stances of interest that gave no sample: no slip value (the foot never
  /// touched, or the walk ended first), an unknown coefficient, or (primitives)
  /// a landing too close to the footprint's rim for K1..K3 to see the primitive.
  std::size_t dropped = 0;
  /// Non-empty when the simulation diverged (SimulationError): the message;
  /// the trial then has no rows. It is a result, reproducible from the seed.
  std::string error;
};

/// How a searched stance of a families-strategy walk failed: "no_support"
/// when its search found no acceptable foothold, "fall" when the walk fell
/// and the stance touched down within `fall_window` [s] before the fall (at
/// or before it), "none" otherwise.
[[nodiscard]] std::string_view stanceFailure(const StanceRecord& stance, const WalkResult& walk,
                                             double fall_window) noexcept;

/// Runs the trials of one protocol.
class SampleCollector {
 public:
  /// Validates the protocol (InputError); for the primitive strategy runs
  /// the probe walk (SimulationError if it diverges, InputError if it does
  /// not give every leg a searched stance, i.e. the distance is too short).
  explicit SampleCollector(CollectionProtocol protocol);

  [[nodiscard]] const CollectionProtocol& protocol() const noexcept { return protocol_; }
  /// Column names of the records, K1..K4 and slip first.
  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }
  /// The columns joined by commas (the CSV header line, no line break).
  [[nodiscard]] std::string header() const;
  /// Primitive strategy: the centre of each leg's primitive (the nominal
  /// foothold of its first stance on flat ground) [m]; NaN for random.
  [[nodiscard]] const std::array<Eigen::Vector2d, kLegCount>& primitiveCentres() const noexcept {
    return centres_;
  }
  /// The walk of trial `trial` (its terrain, path and seeds), as run() runs it.
  [[nodiscard]] WalkSetup trialSetup(std::size_t trial) const;
  /// Runs trial `trial` (< protocol().trialCount(); InputError otherwise).
  [[nodiscard]] TrialSamples run(std::size_t trial) const;

 private:
  [[nodiscard]] TrialSamples samplesFromRandomWalk(std::size_t trial, const WalkSetup& setup,
                                                   const WalkResult& result) const;
  [[nodiscard]] TrialSamples samplesFromPrimitiveWalk(std::size_t trial, const WalkSetup& setup,
                                                      const WalkResult& result) const;
  [[nodiscard]] TrialSamples samplesFromFamilyWalk(std::size_t trial, const WalkSetup& setup,
                                                   const WalkResult& result) const;
  [[nodiscard]] std::uint64_t familySceneSeed(std::size_t trial) const;

  CollectionProtocol protocol_;
  std::vector<std::string> columns_;
  HeightGrid flat_;  // primitive strategy: the ground the primitives are stamped into
  std::array<Eigen::Vector2d, kLegCount> centres_{};
};

}  // namespace foothold
