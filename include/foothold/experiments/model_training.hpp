// Training the shipped descriptor model: collection, validation, file.
//
// `foothold train` runs the whole pipeline that makes a learned planner's
// model from nothing but the simulator: it collects slip samples with the
// random planner on fresh scenes of every terrain family (failures labelled,
// sample_collector.hpp) and with the paper's two strategies (random rough
// ground and the ground-primitive sweep), pools them — each trial one group,
// so cross-validation never splits a walk — chooses the learner's basis by
// grouped k-fold cross-validation on held-out trials, fits it on everything
// with each ridge penalty of the grid, chooses the penalty and the weight k
// of K4 by walking every terrain family, and writes the model with its
// validation, its k, the command that made it and a digest of its training
// data (docs/learning.md, "Slip models"). Collections already complete in
// the work directory are reused, and an interrupted one resumes.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "foothold/control/gait_params.hpp"
#include "foothold/harness/collection_protocol.hpp"
#include "foothold/learning/shared_variance.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/learning/slip_model_search.hpp"

namespace foothold {

/// The inputs of the shipped model: every terrain descriptor except the map
/// certainty (constant on the ground-truth maps the data are collected on),
/// then K3 (the touch-down angle, which no descriptor carries).
[[nodiscard]] std::vector<std::string> defaultModelInputs();

/// Largest number of on-policy rounds of a training.
inline constexpr int kMaxPolicyRounds = 10;

/// What to train.
struct ModelTrainingOptions {
  std::filesystem::path out;       ///< the model file (JSON)
  std::filesystem::path work_dir;  ///< sample files (default: OUT without extension + ".data")
  std::uint64_t seed = 1;          ///< base seed of every collection
  int jobs = 0;                    ///< worker threads; 0 = one per core
  bool quick = false;              ///< the small protocols (a test-sized run)
  /// Collections pooled, any of families, random, primitives (default all three).
  std::vector<CollectionStrategy> sources{
      CollectionStrategy::kFamilies, CollectionStrategy::kRandom, CollectionStrategy::kPrimitives};
  std::size_t family_trials = 0;  ///< 0 = the protocol's default
  /// Terrain families the families collections walk and the choice by
  /// walking compares on (default all). A model trained without a family
  /// can then be benchmarked on it, as on terrain nobody trained for
  /// (docs/learning.md, "Families held out"). Non-empty, no repeats.
  std::vector<TerrainFamily> families{kAllTerrainFamilies.begin(), kAllTerrainFamilies.end()};
  /// The gait of every collection walk and of the walks that choose k
  /// (nullopt: the built-in default), so that a model learns the slip of the
  /// body control it will walk with; `gait_name` names it in the
  /// collections' descriptions (CollectionProtocol::gait_name).
  std::optional<GaitParams> gait;
  std::string gait_name;
  /// Rounds of on-policy collection after the first fit: in round r the
  /// model of round r − 1 chooses the footholds of a families collection of
  /// seed + r (the same number of trials), and the model is fitted again on
  /// everything collected. 0..kMaxPolicyRounds.
  int policy_rounds = 0;
  /// Choosing the weight k of K4 in the selector's Q = P + k·K4 by walking:
  /// the final model walks every terrain family `k_walks` times per
  /// candidate of `k_candidates` (scenes and walks of the seed stream
  /// kTrainingSelection, disjoint from the collections' and the benchmark's),
  /// and the candidate with the lowest geometric mean over the families of
  /// the mean cost of a walk is recorded in the file (SlipModel::
  /// selection()). A walk costs its mean slip per stance, or the families
  /// protocol's failure_slip (1.0) when it fell, failed to start or
  /// diverged. 0 = no walks: the selector's default k.
  int k_walks = 5;
  /// The weights compared, each in 0..1e6, none twice (checked when k_walks > 0).
  std::vector<double> k_candidates{1.0, 2.0, 4.0, 8.0, 16.0};
  /// When the settings are searched (`model` empty) and k_walks > 0, the
  /// ridge penalty is chosen by walking too: every candidate of the chosen
  /// basis (slipModelFinalists(), one per λ of the grid), fitted on
  /// everything, walks with every k, and the (λ, k) pair of the lowest
  /// geometric mean cost is the model written.
  /// false: only the r² choice walks.
  bool walk_penalties = true;
  /// The model's inputs: terrain descriptors and K1..K4, each once (what a
  /// selector can give for every cell), checked before anything is collected.
  std::vector<std::string> inputs = defaultModelInputs();
  /// The learner's settings; empty = chosen by cross-validation over `grid`.
  std::optional<SlipModelOptions> model;
  /// The candidates searched when `model` is empty: the ridge learners by
  /// default (the boosted trees validate better but walk worse, docs/learning.md).
  std::vector<SlipModelOptions> grid = defaultSlipModelGrid();
  CrossValidationOptions validation{.folds = 5, .group_by = "group", .seed = 1};
  std::string command;               ///< recorded in the file
  std::ostream* log = nullptr;       ///< stage lines (nullptr: quiet)
  std::ostream* progress = nullptr;  ///< the collections' progress line (a terminal; nullptr: none)
  const std::atomic<bool>* stop = nullptr;
};

/// What the training did.
struct ModelTrainingResult {
  SlipModel model;
  std::optional<SlipModelSearch> search;  ///< when the settings were searched
  std::size_t samples = 0;                ///< rows the model was fitted on
  std::size_t failures = 0;               ///< of them, labelled failures
  std::size_t groups = 0;                 ///< trials
  std::string data_digest;                ///< of the pooled sample files
  double collection_time = 0.0;           ///< [s]
  double learning_time = 0.0;             ///< [s]
  double selection_time = 0.0;            ///< [s] walking the learners and k candidates
  std::size_t models_walked = 0;          ///< fitted models compared by walking (0: no walks)
  /// How much of the slip the feet of one step share (stepSharedSlip).
  std::optional<SharedVariance> step_shared_slip;
};

/// Runs the pipeline and writes the model atomically. InputError for bad
/// options, a collection stopped early (resumable) or a fit that fails.
[[nodiscard]] ModelTrainingResult trainSlipModel(const ModelTrainingOptions& options);

/// The pooled training set of sample files, each named by its source (one
/// name each, same order, e.g. "families" or "families-policy1"): columns
/// `group` ("<source>:<trial>"), `failure` ("none" where the file has no
/// such column) and `inputs`. InputError on a missing column.
[[nodiscard]] SampleSet poolTrainingSamples(const std::vector<std::filesystem::path>& files,
                                            const std::vector<std::string>& sources,
                                            const std::vector<std::string>& inputs);

/// The share of the slip variance that the stances of one step have in
/// common (learning/shared_variance.hpp), over the stances of the sample
/// files: a step is the three stances of one tripod that `collect` numbers
/// 3s, 3s + 1 and 3s + 2 in a walk (the `stance` column, in file, trial and
/// step). A file without the columns `trial`, `stance` and `leg` (the
/// primitives strategy) is left out; nullopt when none is left or a step's
/// stances are not of one tripod. InputError on a stance or leg field that
/// is not one.
[[nodiscard]] std::optional<SharedVariance> stepSharedSlip(
    const std::vector<std::filesystem::path>& files);

/// FNV-1a (64 bit) over the bytes of `files` in order, as 16 hex digits.
[[nodiscard]] std::string fileDigest(const std::vector<std::filesystem::path>& files);

}  // namespace foothold
