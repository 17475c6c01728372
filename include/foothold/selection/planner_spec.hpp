// Naming a foothold planner and making one: the one factory of the library.
//
// A PlannerSpec says which planner a walk, an evaluation or a single query
// uses and with which parameters: the learned selector (a decision surface,
// Belter et al. 2010, §V, or a slip model over terrain descriptors) or one
// of the baselines (nominal, random, heuristic). makePlanner builds it, and
// plannerSpecFromText reads the names and model files the command line and
// the Python module accept. Everything that makes planners goes through
// these two, so a planner is configured the same way everywhere.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/baseline_planners.hpp"
#include "foothold/selection/foothold_planner.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/selection/surface_planner.hpp"

namespace foothold {

/// Which planner, with its parameters.
struct PlannerSpec {
  enum class Kind { kNominal, kRandom, kHeuristic, kLearned };
  Kind kind = Kind::kNominal;
  /// The decision surface of kLearned (the paper's selector), or
  std::shared_ptr<const DecisionSurface> surface;
  /// the descriptor model of kLearned (SlipModelPlanner); one of the two is
  /// required for it, and the model wins when both are set.
  std::shared_ptr<const SlipModel> model;
  LearnedPlannerParams selector;  ///< kLearned
  RandomPlannerParams random;     ///< kRandom (its generator is seeded by makePlanner's seed)
  HeuristicParams heuristic;      ///< kHeuristic
  int nominal_window = 15;        ///< kNominal: cells per side of the labelled window
};

/// "nominal", "random", "heuristic", "learned".
[[nodiscard]] std::string_view toString(PlannerSpec::Kind kind) noexcept;

/// Builds the planner `spec` names; `seed` seeds the random planner's
/// generator. InputError for a learned spec without a surface or model.
[[nodiscard]] std::unique_ptr<FootholdPlanner> makePlanner(const PlannerSpec& spec,
                                                           std::uint64_t seed);

/// Sets spec.selector.k to the k its slip model was walked with in training
/// (SlipModel::selection()), when it has a model with one; otherwise leaves
/// it. Every place that makes a learned planner of a model and sets its
/// selector parameters calls this after them, so a model walks with its k.
void applyModelSelection(PlannerSpec& spec) noexcept;

/// The learned planner of a decision-surface or slip-model file (told apart
/// by the file's "kind"); a slip model's own k applies (applyModelSelection). InputError naming the
/// file when it cannot be read or is neither.
[[nodiscard]] PlannerSpec learnedPlannerSpec(const std::filesystem::path& model_file);

/// "nominal", "random", "heuristic", "learned" (the model file
/// `default_model`), or the path of a decision-surface or slip-model JSON
/// file (loaded; kLearned). InputError for anything else, naming the text,
/// and for "learned" when `default_model` does not exist.
[[nodiscard]] PlannerSpec plannerSpecFromText(std::string_view text,
                                              const std::filesystem::path& default_model);

}  // namespace foothold
