// The evaluation of the paper's Fig. 7 (Belter et al. 2010, §VI): learned
// footholds against the baselines.
//
// Four decision surfaces are learned (random-terrain data and primitive
// data, each with inputs K1,K2 and K1,K2,K3); then every condition walks the
// same straight path over the same set of rough terrains, one per run:
//   flat               nominal footholds on flat ground (the floor of slip)
//   nominal            nominal footholds (no selection)
//   random             uniformly random reachable cells
//   heuristic          the expert rule (selection/baseline_planners.hpp)
//   <data>-<inputs>    the learned selector with that surface (Q = P + k·K4)
// Run r uses terrain seed deriveSeed(seed, kEvaluationTerrain, r) and walk
// seed deriveSeed(seed, kEvaluationRun, r) in every condition (common
// random numbers: the conditions differ only in their footholds, which
// makes their comparison sharper). For each condition: mean and standard
// deviation over runs of the accumulated slippage (sum of r over a run's
// stances), mean per-stance slip, falls and steps not achievable.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "foothold/harness/collection_protocol.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/terrain/rough_terrain.hpp"

namespace foothold {

/// A surface to learn: from which data, over which inputs.
struct SurfaceVariant {
  std::string name;  ///< "<data>-<inputs>", e.g. "primitives-K1K2K3"
  CollectionStrategy data = CollectionStrategy::kRandom;
  std::vector<CoefficientId> inputs;
};

/// The paper's four: random-K1K2, random-K1K2K3, primitives-K1K2, primitives-K1K2K3.
[[nodiscard]] std::vector<SurfaceVariant> paperSurfaceVariants();

/// How the surfaces are fitted (learning module defaults: 10 bins per axis, degree 3).
struct LearningParams {
  DiscretiserParams bins;
  FitOptions fit;
};

/// A learned surface, or why it could not be learned.
struct LearnedSurface {
  SurfaceVariant variant;
  std::shared_ptr<const DecisionSurface> surface;  ///< null when the fit failed
  std::string error;                               ///< the fit's InputError message
  /// Why the surface has no validation record (surface->validation()), if it has none.
  std::string validation_error;
  std::size_t samples = 0;  ///< samples it was learned from
};

/// Discretises `samples` over the variant's inputs and fits the polynomial,
/// then cross-validates the same learning on held-out trials (5 folds by the
/// `trial` column, cross_validation.hpp) and attaches the result to the
/// surface. A fit the data cannot support (too few bins for the degree, …)
/// is returned with its error, not thrown: the evaluation reports it; a
/// validation that cannot be made leaves the surface without one and says
/// why in validation_error.
[[nodiscard]] LearnedSurface learnSurface(const SurfaceVariant& variant, const SampleSet& samples,
                                          const LearningParams& params = {});

/// The walks of the evaluation.
struct EvaluationProtocol {
  std::uint64_t seed = 1;                  ///< base seed of terrains and walks
  int runs = 3;                            ///< runs (terrains) per condition, ≥ 1 (the paper: 3)
  double distance = 1.0;                   ///< straight walk per run [m], (0, 1.5]
  RoughTerrainParams rough;                ///< the rough terrains (default 3 cm)
  Eigen::Vector2d terrain_size{2.0, 2.0};  ///< [m]
  MapSource map_source = MapSource::kTruth;  ///< what the planners read
  LearnedPlannerParams selector;             ///< the learned selector (k = 8, 15 × 15)

  /// InputError naming the field when out of range.
  void validate() const;
};

/// One condition of the comparison.
struct EvaluationCondition {
  std::string name;
  PlannerSpec planner;
  bool flat_terrain = false;  ///< walk flat ground instead of the rough terrains
  std::string unavailable;    ///< non-empty: not run, and why (a surface that failed to fit)
};

/// flat, nominal, random, heuristic, then one per surface (in order), with
/// the protocol's selector parameters for the learned ones.
[[nodiscard]] std::vector<EvaluationCondition> fig7Conditions(
    const std::vector<LearnedSurface>& surfaces, const EvaluationProtocol& protocol);

/// One walk of one condition.
struct EvaluationRun {
  int run = 0;
  std::uint64_t terrain_seed = 0;  ///< 0 for flat ground
  std::uint64_t walk_seed = 0;
  double total_slip = 0.0;  ///< accumulated slippage Σ r
  double mean_slip = 0.0;   ///< per stance (NaN without a slip value)
  int slip_samples = 0;
  bool fell = false;
  bool completed = false;
  int steps_not_achievable = 0;
  double distance = 0.0;               ///< trunk path length [m]
  double heading_error = 0.0;          ///< [rad]
  double max_orientation_error = 0.0;  ///< [rad]
  double wall_time = 0.0;              ///< [s]
  std::string error;                   ///< non-empty: the simulation diverged (no numbers)
};

/// The numbers of one condition over its runs.
struct ConditionSummary {
  std::string name;
  std::string unavailable;  ///< copied from the condition
  int runs = 0;             ///< runs with numbers (not diverged)
  /// Mean and sample standard deviation (n − 1; 0 for one run) over runs of
  /// the accumulated slippage; NaN without runs.
  double mean_total_slip = 0.0, std_total_slip = 0.0;
  double mean_slip = 0.0;        ///< mean over runs of the per-stance mean slip
  int falls = 0;                 ///< runs that fell
  int steps_not_achievable = 0;  ///< summed over runs
  std::vector<EvaluationRun> per_run;
};

/// All conditions.
struct EvaluationResult {
  EvaluationProtocol protocol;
  std::vector<ConditionSummary> conditions;
  double wall_time = 0.0;  ///< [s]

  /// The condition called `name`, or nullptr.
  [[nodiscard]] const ConditionSummary* find(std::string_view name) const noexcept;
};

/// Where an evaluation journals its walks as they finish
/// (harness/record_journal.hpp), so that a stopped or killed evaluation
/// continues where it was.
struct EvaluationJournal {
  std::filesystem::path path;  ///< the journal file; empty = no journal
  /// Keep the walks of an existing journal of the same evaluation (the same
  /// protocol, conditions and surfaces) and run only the others; false: an
  /// existing journal is an InputError.
  bool resume = false;
};

/// Runs every available condition × run on `jobs` threads (0 = one per
/// core); `progress(done, total)` after each walk (serialised). The result
/// does not depend on the number of jobs, nor on whether it was resumed from
/// `journal`. When `stop` is raised, the running walks end (unjournaled), no
/// further walk starts, and an InputError says the evaluation was
/// interrupted (there is no partial result; the journal keeps the finished
/// walks).
[[nodiscard]] EvaluationResult runEvaluation(
    const std::vector<EvaluationCondition>& conditions, const EvaluationProtocol& protocol,
    int jobs = 0, const std::function<void(std::size_t, std::size_t)>& progress = {},
    const std::atomic<bool>* stop = nullptr, const EvaluationJournal& journal = {});

/// Writes DIR/<stem>.csv (condition,runs,mean_total_slip,std_total_slip,
/// mean_slip,falls,steps_not_achievable; "nan" for an unavailable condition)
/// and DIR/<stem>.json (the same plus every run and the protocol), atomically.
void writeEvaluation(const EvaluationResult& result, const std::filesystem::path& dir,
                     const std::string& stem = "fig7");

}  // namespace foothold
