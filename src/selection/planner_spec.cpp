#include "foothold/selection/planner_spec.hpp"

#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

std::string_view toString(PlannerSpec::Kind kind) noexcept {
  switch (kind) {
    case PlannerSpec::Kind::kNominal:
      return "nominal";
    case PlannerSpec::Kind::kRandom:
      return "random";
    case PlannerSpec::Kind::kHeuristic:
      return "heuristic";
    case PlannerSpec::Kind::kLearned:
      return "learned";
  }
  return "?";
}

std::unique_ptr<FootholdPlanner> makePlanner(const PlannerSpec& spec, std::uint64_t seed) {
  switch (spec.kind) {
    case PlannerSpec::Kind::kNominal:
      return std::make_unique<NominalPlanner>(spec.nominal_window);
    case PlannerSpec::Kind::kRandom:
      return std::make_unique<RandomPlanner>(spec.random, seed);
    case PlannerSpec::Kind::kHeuristic:
      return std::make_unique<HeuristicPlanner>(spec.heuristic);
    case PlannerSpec::Kind::kLearned:
      if (spec.model) return std::make_unique<SlipModelPlanner>(spec.model, spec.selector);
      if (!spec.surface) {
        throw InputError("planner: the learned planner needs a decision surface or a slip model");
      }
      return std::make_unique<SurfacePlanner>(spec.surface, spec.selector);
  }
  throw InputError("planner: unknown kind");
}

void applyModelSelection(PlannerSpec& spec) noexcept {
  if (spec.model && spec.model->selection()) spec.selector.k = spec.model->selection()->k;
}

PlannerSpec learnedPlannerSpec(const std::filesystem::path& model_file) {
  PlannerSpec spec;
  spec.kind = PlannerSpec::Kind::kLearned;
  if (modelFileKind(model_file) == kSlipModelKind) {
    spec.model = std::make_shared<const SlipModel>(loadSlipModel(model_file));
    applyModelSelection(spec);
  } else {
    spec.surface = std::make_shared<const DecisionSurface>(DecisionSurface::load(model_file));
  }
  return spec;
}

PlannerSpec plannerSpecFromText(std::string_view text, const std::filesystem::path& default_model) {
  PlannerSpec spec;
  if (text == "nominal") {
    spec.kind = PlannerSpec::Kind::kNominal;
  } else if (text == "random") {
    spec.kind = PlannerSpec::Kind::kRandom;
  } else if (text == "heuristic") {
    spec.kind = PlannerSpec::Kind::kHeuristic;
  } else {
    const std::filesystem::path path =
        text == "learned" ? default_model : std::filesystem::path{std::string(text)};
    if (path.extension() != ".json") {
      throw InputError("planner: '" + std::string(text) +
                       "' is not nominal, random, heuristic, learned or a decision-surface or "
                       "slip-model .json file");
    }
    if (text == "learned" && !std::filesystem::exists(path)) {
      throw InputError("planner learned: the default model " + path.string() +
                       " does not exist (train one with `foothold train --out FILE` and set "
                       "FOOTHOLD_MODEL, or give the model file as the planner)");
    }
    spec = learnedPlannerSpec(path);
  }
  return spec;
}

}  // namespace foothold
