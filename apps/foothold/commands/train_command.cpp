// `foothold train`: make a learned planner's slip model from the simulator
// alone (collection on every terrain family and the paper's two strategies,
// grouped cross-validation, fit, file). The pipeline is
// foothold::trainSlipModel (experiments).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/experiments/model_training.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold::cli {
namespace {

struct TrainOptions {
  std::string out;
  std::string work_dir;
  std::uint64_t seed = 1;
  int jobs = 0;
  bool quick = false;
  std::size_t family_trials = 0;
  std::string families;
  std::string gait;  ///< empty: the built-in gait
  int policy_rounds = 0;
  int k_walks = 5;
  std::string k_candidates;  ///< empty: the library's default
  std::string inputs;        ///< empty: defaultModelInputs()
  bool walk_penalties = true;
  std::string sources = "families";
  std::string basis;
  std::string learners = "ridge";
  int degree = 2;
  int knots = 6;
  bool interactions = false;
  double lambda = 1e-2;
  int trees = 200;
  int depth = 4;
  double learning_rate = 0.05;
  int folds = 5;
  std::uint64_t cv_seed = 1;
};

// The comma-separated form the list options take, for their help texts.
std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ",") + name;
  return text;
}

std::string formatKCandidates(const std::vector<double>& ks) {
  std::vector<std::string> texts;
  for (const double k : ks)
    texts.push_back(formatNumber(k));
  return joinNames(texts);
}

std::string commandLine(const TrainOptions& o) {
  std::string line = fmt::format(
      "foothold train --out {} --seed {} --sources {} --folds {} "
      "--cv-seed {}",
      o.out, o.seed, o.sources, o.folds, o.cv_seed);
  if (o.quick) line += " --quick";
  if (o.family_trials > 0) line += fmt::format(" --family-trials {}", o.family_trials);
  if (!o.families.empty()) line += " --families " + o.families;
  if (!o.gait.empty()) line += " --gait " + o.gait;
  if (o.policy_rounds > 0) line += fmt::format(" --policy-rounds {}", o.policy_rounds);
  if (o.k_walks != 5) line += fmt::format(" --k-walks {}", o.k_walks);
  if (!o.k_candidates.empty()) line += " --k-candidates " + o.k_candidates;
  if (!o.inputs.empty()) line += " --inputs " + o.inputs;
  if (o.basis.empty() && !o.walk_penalties) line += " --no-walk-penalties";
  if (o.basis.empty() && o.learners != "ridge") line += " --learners " + o.learners;
  if (o.basis == "boosted-trees") {
    line += fmt::format(" --basis {} --trees {} --depth {} --learning-rate {}", o.basis, o.trees,
                        o.depth, o.learning_rate);
  } else if (!o.basis.empty()) {
    line += fmt::format(" --basis {} --degree {} --knots {} --lambda {}{}", o.basis, o.degree,
                        o.knots, o.lambda, o.interactions ? " --interactions" : "");
  }
  return line;
}

void runTrain(const TrainOptions& o) {
  ModelTrainingOptions options;
  options.out = o.out;
  options.work_dir = o.work_dir;
  options.seed = o.seed;
  options.jobs = o.jobs;
  options.quick = o.quick;
  options.family_trials = o.family_trials;
  if (!o.families.empty()) {
    options.families.clear();
    for (const std::string& name : splitList(o.families, "--families"))
      options.families.push_back(parseTerrainFamily(name));
  }
  if (!o.inputs.empty()) options.inputs = splitList(o.inputs, "--inputs");
  if (!o.gait.empty()) {
    // Named by its text's digest: a collection walked with another gait is
    // collected anew, not reused.
    const std::string text = readTextFile(o.gait, "gait file");
    options.gait = parseGaitParams(text, std::filesystem::path(o.gait).filename().string());
    Fnv1a64 hash;
    hash.add(text);
    options.gait_name = hash.digest();
  }
  options.policy_rounds = o.policy_rounds;
  options.k_walks = o.k_walks;
  if (!o.k_candidates.empty()) {
    if (o.k_walks == 0) {
      throw InputError("--k-candidates is for the walks that choose k, and --k-walks 0 walks none");
    }
    const std::vector<std::string> items = splitList(o.k_candidates, "--k-candidates");
    options.k_candidates.clear();
    for (const std::string& item : items)
      options.k_candidates.push_back(parseNumberList(item, 1, "--k-candidates").front());
  }
  options.walk_penalties = o.walk_penalties;
  options.sources.clear();
  for (const std::string& name : splitList(o.sources, "--sources"))
    options.sources.push_back(parseCollectionStrategy(name));
  options.grid.clear();
  if (o.learners != "boosted-trees") options.grid = defaultSlipModelGrid();
  if (o.learners != "ridge") {
    for (const SlipModelOptions& candidate : boostedTreesGrid())
      options.grid.push_back(candidate);
  }
  if (!o.basis.empty()) {
    SlipModelOptions model;
    model.basis = o.basis == "polynomial"      ? SlipBasisKind::kPolynomial
                  : o.basis == "boosted-trees" ? SlipBasisKind::kBoostedTrees
                                               : SlipBasisKind::kHinge;
    model.trees.trees = o.trees;
    model.trees.max_depth = o.depth;
    model.trees.learning_rate = o.learning_rate;
    model.degree = o.degree;
    model.knots = o.knots;
    model.interactions = o.interactions;
    model.ridge_lambda = o.lambda;
    options.model = model;
  }
  options.validation.folds = o.folds;
  options.validation.seed = o.cv_seed;
  options.command = commandLine(o);
  options.log = &std::cout;
  options.progress = ::isatty(::fileno(stderr)) != 0 ? &std::cerr : nullptr;

  const InterruptFlag interrupt;
  options.stop = interrupt.flag();
  const ModelTrainingResult r = trainSlipModel(options);
  std::cout << fmt::format(
      "train: collection {:.1f} s, learning {:.1f} s, walking {:.1f} s, data {}\n",
      r.collection_time, r.learning_time, r.selection_time, r.data_digest);
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* sub = app.add_subcommand(
      "train",
      "Train the learned planner's slip model from simulation alone: collect slip samples with "
      "random footholds on fresh scenes of every terrain family (failures labelled; with "
      "--sources also the paper's random-terrain and primitive strategies), choose the "
      "learner (a ridge basis or boosted trees) and its settings "
      "by cross-validation on held-out trials and by walking (unless --basis is given), fit on all "
      "of it and write OUT with its validation, its command and the digest of its data. Complete "
      "collections in the work directory are reused; an interrupted one resumes. Use the model "
      "with --planner OUT, or as the default of --planner learned through $FOOTHOLD_MODEL. See "
      "docs/learning.md.");
  sub->add_option("--out", options->out, "The model file (JSON).")->required();
  sub->add_option("--work-dir", options->work_dir,
                  "Where the sample files go (default: OUT without .json, plus .data).");
  sub->add_option("--seed", options->seed, "Base seed of every collection (default 1).");
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_flag("--quick", options->quick,
                "The small collection protocols (families 3 per family; a test-sized run).");
  sub->add_option("--family-trials", options->family_trials,
                  "Trials of the families collection (default 30 per family, 300).")
      ->check(atLeast(1));
  sub->add_option("--families", options->families,
                  "Comma-separated terrain families the collection walks and the choice by "
                  "walking compares on (default: all of " +
                      terrainFamilyNames() +
                      "); leave one out to benchmark the model on terrain it never saw.");
  sub->add_option("--gait", options->gait,
                  "Gait YAML file every collection walk and the walks that choose k use "
                  "(default: configs/gait.yaml values), e.g. configs/gait-follow-steps.yaml.");
  sub->add_option("--policy-rounds", options->policy_rounds,
                  "Rounds of on-policy collection: each walks the families collection again "
                  "with the model just fitted choosing the footholds, then fits again on "
                  "everything (default 0).")
      ->check(CLI::Range(0, kMaxPolicyRounds));
  sub->add_option("--k-walks", options->k_walks,
                  "Walks per terrain family and candidate k that choose the weight k of K4 "
                  "the model is used with, and its ridge penalty (default 5; 0: no walks, the "
                  "r2 choice with the selector's default k = 8).")
      ->check(CLI::Range(0, 1000));
  sub->add_option("--k-candidates", options->k_candidates,
                  "Comma-separated weights k of K4 the walks compare, each in 0..1e6, none "
                  "twice (default " +
                      formatKCandidates(ModelTrainingOptions{}.k_candidates) + ").");
  CLI::Option* walk_penalties = sub->add_flag(
      "!--no-walk-penalties", options->walk_penalties,
      "Without --basis: choose k by walking the cross-validated basis with its own ridge "
      "penalty only (default: every penalty of the grid walks with every k, and the pair that "
      "walks best is written).");
  sub->add_option("--inputs", options->inputs,
                  "Comma-separated inputs of the model, each a terrain descriptor or K1..K4 "
                  "(default: " +
                      joinNames(defaultModelInputs()) + ").");
  sub->add_option("--sources", options->sources,
                  "Collections pooled, comma-separated from families, random, primitives "
                  "(default families).");
  CLI::Option* basis =
      sub->add_option("--basis", options->basis,
                      "Fix the learner instead of searching: hinge, polynomial or boosted-trees.")
          ->check(CLI::IsMember({"hinge", "polynomial", "boosted-trees"}));
  // Without --basis the search chooses these: giving one is a mistake, not a
  // setting to ignore.
  sub->add_option("--degree", options->degree, "With --basis polynomial: degree 1..3 (default 2).")
      ->needs(basis);
  sub->add_option("--knots", options->knots, "With --basis hinge: knots per input (default 6).")
      ->needs(basis);
  sub->add_flag("--interactions", options->interactions,
                "With --basis hinge: add the pairwise products of the inputs.")
      ->needs(basis);
  sub->add_option("--lambda", options->lambda,
                  "With --basis hinge or polynomial: ridge penalty (default 0.01).")
      ->needs(basis);
  sub->add_option("--trees", options->trees,
                  "With --basis boosted-trees: boosting rounds (default 200).")
      ->needs(basis);
  sub->add_option("--depth", options->depth,
                  "With --basis boosted-trees: depth of each tree (default 4).")
      ->needs(basis);
  sub->add_option("--learning-rate", options->learning_rate,
                  "With --basis boosted-trees: shrinkage of each tree (default 0.05).")
      ->needs(basis);
  sub->add_option("--learners", options->learners,
                  "Without --basis, the candidates the search chooses among: ridge (the "
                  "polynomial and hinge bases, default), boosted-trees or all.")
      ->check(CLI::IsMember({"ridge", "boosted-trees", "all"}))
      ->excludes(basis);
  walk_penalties->excludes(basis);
  sub->add_option("--folds", options->folds,
                  "Cross-validation folds, by trial (default 5; at least 2).");
  sub->add_option("--cv-seed", options->cv_seed, "Seed of the fold assignment (default 1).");
  sub->callback([options] { runTrain(*options); });
}

}  // namespace foothold::cli
