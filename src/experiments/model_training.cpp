#include "foothold/experiments/model_training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string_view>
#include <utility>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/first_repeat.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/experiments/gauntlet.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/robot/leg_id.hpp"
#include "foothold/selection/slip_model_planner.hpp"

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool isCoefficientName(std::string_view name) {
  return name == "K1" || name == "K2" || name == "K3" || name == "K4";
}

std::size_t labelColumn(const SampleSet& set, std::string_view name) {
  const auto it = std::find(set.label_names.begin(), set.label_names.end(), name);
  return it == set.label_names.end() ? set.label_names.size()
                                     : static_cast<std::size_t>(it - set.label_names.begin());
}

void say(std::ostream* log, const std::string& line) {
  if (log != nullptr) *log << line << '\n' << std::flush;
}

std::size_t familyTrials(const ModelTrainingOptions& o, const CollectionProtocol& protocol) {
  const std::size_t per_family = o.quick ? 3 : 30;
  return o.family_trials > 0 ? o.family_trials : per_family * protocol.families.families.size();
}

// Pools `files`, chooses the learner (or validates the given one), fits it
// on everything and puts it and its counts into `result`. `finalists` gets
// the models to compare by walking, each fitted on everything with its own
// validation: result.model first, then the search's other finalists.
void learnFromFiles(const ModelTrainingOptions& o, const std::vector<std::filesystem::path>& files,
                    const std::vector<std::string>& names, ModelTrainingResult& result,
                    std::vector<SlipModel>& finalists) {
  const auto t1 = Clock::now();
  const SampleSet pooled = poolTrainingSamples(files, names, o.inputs);
  const SlipDataset data = slipDatasetFromSamples(pooled, o.inputs);
  result.samples = data.rows();
  result.failures = 0;
  const std::size_t failure_column = 1;
  for (std::size_t row : data.source_rows) {
    if (pooled.labels[row * pooled.label_names.size() + failure_column] != "none") {
      ++result.failures;
    }
  }
  const FoldAssignment folds = assignFolds(pooled, o.validation);
  result.groups = folds.groups;
  say(o.log, fmt::format("train: {} samples ({} failures, {} left out with an unknown input) "
                         "from {} trials",
                         result.samples, result.failures, data.dropped_non_finite, result.groups));
  result.step_shared_slip = stepSharedSlip(files);
  if (result.step_shared_slip && std::isfinite(result.step_shared_slip->intraclass_correlation)) {
    const SharedVariance& shared = *result.step_shared_slip;
    say(o.log, fmt::format("train: the feet of one step share {:.0f} % of the slip variance "
                           "(intraclass correlation over {} steps; a foot's slip correlates "
                           "{:.2f} with the other feet's mean)",
                           100.0 * shared.intraclass_correlation, shared.groups,
                           shared.others_correlation));
  }
  // (options, validation) of every model to fit, the first the chosen one.
  std::vector<std::pair<SlipModelOptions, SlipModelValidation>> fits;
  if (o.model) {
    const SlipModelCrossValidation cv =
        crossValidateSlipModel(pooled, data, *o.model, o.validation);
    SlipModelValidation validation;
    validation.folds = o.validation.folds;
    validation.group_by = o.validation.group_by;
    validation.seed = o.validation.seed;
    validation.quality = cv.quality;
    validation.candidates = 1;
    fits.emplace_back(*o.model, validation);
    result.search.reset();
  } else {
    SlipModelSearch search = searchSlipModel(pooled, data, o.grid, o.validation);
    std::vector<std::size_t> chosen = slipModelFinalists(search);
    if (o.k_walks == 0 || !o.walk_penalties) chosen.resize(1);
    for (const std::size_t i : chosen) {
      SlipModelValidation validation = search.validation;
      validation.quality = search.candidates[i].quality;
      fits.emplace_back(search.candidates[i].options, validation);
    }
    result.search = std::move(search);
  }
  result.data_digest = fileDigest(files);
  SlipModelProvenance provenance;
  provenance.command = o.command;
  provenance.data_digest = result.data_digest;
  provenance.samples = result.samples;
  provenance.groups = result.groups;
  finalists.clear();
  for (const auto& [options, validation] : fits) {
    finalists.push_back(
        SlipModel::fit(data, options).withValidation(validation).withProvenance(provenance));
    say(o.log, fmt::format("train: {}{}: held-out r2 {:.3f}, rmse {:.4f}, Spearman {:.3f} (n {}, "
                           "{} folds by trial)",
                           finalists.size() == 1 ? "" : "finalist: ", describe(options),
                           validation.quality.r2, validation.quality.rmse,
                           validation.quality.spearman, validation.quality.n, validation.folds));
  }
  result.model = finalists.front();
  result.learning_time += secondsSince(t1);
}

// What a selector can give a model for every cell (SlipModelPlanner): the
// terrain descriptors and K1..K4. Checked before any collection, so that a
// misspelt name fails at once, not after minutes of walking.
void validateModelInputs(const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw InputError("train: no model input");
  try {
    for (const std::string& name : inputs)
      requireSlipModelInput(name);
  } catch (const InputError& e) {
    throw InputError(std::string("train: ") + e.what());
  }
  if (const RepeatedItem r = firstRepeat(inputs); r.again < inputs.size()) {
    throw InputError("train: model input '" + inputs[r.again] + "' given twice");
  }
}

}  // namespace

std::vector<std::string> defaultModelInputs() {
  std::vector<std::string> inputs;
  for (std::string_view name : descriptorNames()) {
    if (name != "certainty") inputs.emplace_back(name);
  }
  inputs.emplace_back("K3");
  return inputs;
}

std::optional<SharedVariance> stepSharedSlip(const std::vector<std::filesystem::path>& files) {
  std::vector<double> slips;
  std::vector<std::size_t> steps;
  // Each step's tripod (0 or 1), by its number in `steps`.
  std::vector<int> tripods;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const SampleSet set = loadSampleSet(files[f], {});
    const std::size_t width = set.label_names.size();
    const std::size_t trial = labelColumn(set, "trial");
    const std::size_t stance = labelColumn(set, "stance");
    const std::size_t leg = labelColumn(set, "leg");
    if (trial == width || stance == width || leg == width) continue;
    // Stances are in walk order within a trial, so a step's three are
    // adjacent: a new number whenever (trial, step) changes.
    std::string last_trial;
    long last_step = -1;
    for (std::size_t s = 0; s < set.size(); ++s) {
      const std::string* row = set.labels.data() + s * width;
      const std::optional<int> l = legFromName(row[leg]);
      std::size_t parsed = 0;
      long index = -1;
      try {
        index = std::stol(row[stance], &parsed);
      } catch (const std::exception&) {
        parsed = 0;
      }
      if (!l || parsed != row[stance].size() || index < 0) {
        throw InputError(files[f].string() + ": sample " + std::to_string(s) +
                         " has no valid stance index and leg ('" + row[stance] + "', '" + row[leg] +
                         "')");
      }
      const long step = index / 3;
      if (steps.empty() || row[trial] != last_trial || step != last_step) {
        tripods.push_back(tripodGroupOf(*l));
        last_trial = row[trial];
        last_step = step;
      } else if (tripods.back() != tripodGroupOf(*l)) {
        return std::nullopt;
      }
      steps.push_back(tripods.size() - 1);
      slips.push_back(set.samples[s].slip);
    }
  }
  if (slips.empty()) return std::nullopt;
  return sharedVariance(slips, steps);
}

std::string fileDigest(const std::vector<std::filesystem::path>& files) {
  Fnv1a64 hash;
  for (const std::filesystem::path& path : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read");
    char buffer[1 << 16];
    while (in) {
      in.read(buffer, sizeof buffer);
      hash.add(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
    }
  }
  return hash.digest();
}

SampleSet poolTrainingSamples(const std::vector<std::filesystem::path>& files,
                              const std::vector<std::string>& sources,
                              const std::vector<std::string>& inputs) {
  if (files.size() != sources.size()) {
    throw InputError("training: one source name per sample file is needed");
  }
  SampleSet pooled;
  pooled.label_names = {"group", "failure"};
  for (const std::string& name : inputs) {
    if (!isCoefficientName(name)) pooled.label_names.push_back(name);
  }
  for (std::size_t f = 0; f < files.size(); ++f) {
    const SampleSet set = loadSampleSet(files[f], {});
    const std::size_t width = set.label_names.size();
    const std::size_t trial = labelColumn(set, "trial");
    if (trial == width) throw InputError(files[f].string() + ": no column 'trial'");
    const std::size_t failure = labelColumn(set, "failure");
    std::vector<std::size_t> columns;
    for (std::size_t c = 2; c < pooled.label_names.size(); ++c) {
      const std::size_t column = labelColumn(set, pooled.label_names[c]);
      if (column == width) {
        throw InputError(files[f].string() + ": no column '" + pooled.label_names[c] +
                         "' (collected by an older foothold? collect it again)");
      }
      columns.push_back(column);
    }
    const std::string prefix = sources[f] + ":";
    for (std::size_t s = 0; s < set.size(); ++s) {
      const std::string* row = set.labels.data() + s * width;
      pooled.samples.push_back(set.samples[s]);
      pooled.labels.push_back(prefix + row[trial]);
      pooled.labels.push_back(failure == width ? std::string("none") : row[failure]);
      for (std::size_t column : columns)
        pooled.labels.push_back(row[column]);
    }
  }
  return pooled;
}

// Walks every finalist with every candidate k on scenes of every family and
// returns the best pair's model with its k recorded (ModelTrainingOptions::
// k_walks and walk_penalties).
SlipModel chooseByWalking(const ModelTrainingOptions& o, const std::vector<SlipModel>& finalists) {
  GauntletOptions g;
  g.walks = o.k_walks;
  g.seed = deriveSeed(o.seed, SeedStream::kTrainingSelection, 0);
  g.jobs = o.jobs;
  g.families = o.families;
  if (o.gait) g.gait = *o.gait;
  const std::size_t ks = o.k_candidates.size();
  for (std::size_t m = 0; m < finalists.size(); ++m) {
    const auto shared = std::make_shared<const SlipModel>(finalists[m]);
    for (const double k : o.k_candidates) {
      PlannerSpec spec;
      spec.kind = PlannerSpec::Kind::kLearned;
      spec.model = shared;
      spec.selector.k = k;
      g.planners.push_back({fmt::format("m{} k={}", m + 1, k), spec});
    }
  }
  say(o.log, fmt::format("train: choosing {}k by walking {} candidates, {} walks each ({} per "
                         "family)",
                         finalists.size() > 1 ? "the penalty and " : "", g.planners.size(),
                         g.walks * g.families.size(), g.walks));
  ProgressLine line(o.progress, "k");
  g.progress = [&line](std::size_t done, std::size_t total) {
    line.update(done, total, 0, "walks");
  };
  g.stop_requested = [&o] { return o.stop != nullptr && o.stop->load(); };
  const GauntletResult walked = runGauntlet(g);
  line.finish();
  // A walk costs its mean slip per stance, or the failure slip of the
  // training labels when it fell, failed to start or diverged: one fall in a
  // family's few walks weighs like the slip it stands for, not as a veto
  // that a lucky, worse-slipping candidate wins by.
  const double failure_cost =
      defaultCollectionProtocol(CollectionStrategy::kFamilies, o.quick).families.failure_slip;
  std::vector<double> scores(g.planners.size(), 0.0);
  std::vector<int> falls(g.planners.size(), 0);
  std::size_t best = 0;
  for (std::size_t c = 0; c < g.planners.size(); ++c) {
    double log_sum = 0.0;
    for (const TerrainFamily family : g.families) {
      const GauntletWalkCost cost =
          gauntletWalkCost(walked.runs, family, g.planners[c].name, failure_cost);
      falls[c] += cost.failures;
      if (!(cost.mean_cost > 0.0)) {
        throw InputError("train: the walks with k = " + formatNumber(o.k_candidates[c % ks]) +
                         " on " + std::string(toString(family)) + " measured no slip");
      }
      log_sum += std::log(cost.mean_cost);
    }
    scores[c] = std::exp(log_sum / static_cast<double>(g.families.size()));
    if (c % ks == 0 && finalists.size() > 1) {
      say(o.log,
          fmt::format("train:   model {}: {}", c / ks + 1, describe(finalists[c / ks].options())));
    }
    say(o.log, fmt::format("train:   k = {}: geometric mean cost {:.4f}, {} falls",
                           o.k_candidates[c % ks], scores[c], falls[c]));
    if (scores[c] < scores[best]) best = c;
  }
  const std::size_t learner = best / ks;
  SlipModelSelection selection;
  selection.candidates = o.k_candidates;
  selection.scores.assign(scores.begin() + static_cast<std::ptrdiff_t>(learner * ks),
                          scores.begin() + static_cast<std::ptrdiff_t>((learner + 1) * ks));
  selection.walks = static_cast<std::size_t>(g.walks) * g.families.size();
  selection.seed = g.seed;
  selection.k = o.k_candidates[best % ks];
  say(o.log, finalists.size() > 1 ? fmt::format("train: model {} ({}), k = {}", learner + 1,
                                                describe(finalists[learner].options()), selection.k)
                                  : fmt::format("train: k = {}", selection.k));
  return finalists[learner].withSelection(std::move(selection));
}

ModelTrainingResult trainSlipModel(const ModelTrainingOptions& o) {
  if (o.out.empty()) throw InputError("train: no output file");
  if (o.sources.empty()) throw InputError("train: no data source");
  if (const RepeatedItem r = firstRepeat(o.sources); r.again < o.sources.size()) {
    throw InputError("train: data source " + std::string(toString(o.sources[r.again])) +
                     " given twice (its samples would be pooled twice)");
  }
  if (o.jobs < 0) throw InputError("train: jobs must be >= 0 (0 = one per core)");
  if (o.policy_rounds < 0 || o.policy_rounds > kMaxPolicyRounds) {
    throw InputError("train: policy rounds " + std::to_string(o.policy_rounds) +
                     " is out of range (0.." + std::to_string(kMaxPolicyRounds) + ")");
  }
  if (o.model) o.model->validate();
  if (o.k_walks < 0 || o.k_walks > 1000) {
    throw InputError("train: k walks " + std::to_string(o.k_walks) + " is out of range (0..1000)");
  }
  if (o.k_walks > 0) {
    SlipModelSelection probe;  // the candidates alone, checked before any work
    probe.candidates = o.k_candidates;
    probe.scores.assign(o.k_candidates.size(), 0.0);
    probe.k = o.k_candidates.empty() ? -1.0 : o.k_candidates.front();
    probe.walks = 1;
    try {
      probe.validate();
    } catch (const InputError& e) {
      throw InputError(std::string("train: k candidates: ") + e.what());
    }
    if (const RepeatedItem r = firstRepeat(o.k_candidates); r.again < o.k_candidates.size()) {
      throw InputError("train: k candidate " + formatNumber(o.k_candidates[r.again]) +
                       " given twice");
    }
  }
  o.validation.validate();
  validateModelInputs(o.inputs);
  if (o.families.empty()) throw InputError("train: no terrain family");
  if (const RepeatedItem r = firstRepeat(o.families); r.again < o.families.size()) {
    throw InputError("train: terrain family " + std::string(toString(o.families[r.again])) +
                     " given twice");
  }
  const std::filesystem::path work =
      o.work_dir.empty() ? std::filesystem::path(o.out).replace_extension(".data") : o.work_dir;
  std::filesystem::create_directories(work);

  ModelTrainingResult result;
  std::vector<SlipModel> finalists;
  std::vector<std::filesystem::path> files;
  std::vector<std::string> names;
  const auto t0 = Clock::now();
  for (CollectionStrategy strategy : o.sources) {
    CollectionProtocol protocol = defaultCollectionProtocol(strategy, o.quick);
    protocol.seed = o.seed;
    protocol.families.families = o.families;
    protocol.gait = o.gait;
    protocol.gait_name = o.gait_name;
    if (strategy == CollectionStrategy::kFamilies) protocol.trials = familyTrials(o, protocol);
    const std::filesystem::path path =
        work / ("samples-" + std::string(toString(strategy)) + ".csv");
    say(o.log, fmt::format("train: collecting {} ({} trials) into {}", toString(strategy),
                           protocol.trialCount(), path.string()));
    (void)collectOrReuse(protocol, path, o.jobs, o.progress, o.stop);
    files.push_back(path);
    names.emplace_back(toString(strategy));
  }
  result.collection_time = secondsSince(t0);
  for (int round = 0;; ++round) {
    learnFromFiles(o, files, names, result, finalists);
    if (round == o.policy_rounds) break;
    // The model just fitted walks fresh family scenes (the protocol's seed
    // moved on by the round). Its own choices, pooled with everything
    // before, show the next fit where the cells it preferred slip more than
    // it predicted.
    const auto t2 = Clock::now();
    CollectionProtocol protocol = defaultCollectionProtocol(CollectionStrategy::kFamilies, o.quick);
    protocol.seed = o.seed + static_cast<std::uint64_t>(round) + 1;
    protocol.families.families = o.families;
    protocol.gait = o.gait;
    protocol.gait_name = o.gait_name;
    protocol.trials = familyTrials(o, protocol);
    protocol.policy = std::make_shared<const SlipModel>(result.model);
    const std::string name = "families-policy" + std::to_string(round + 1);
    const std::filesystem::path path = work / ("samples-" + name + ".csv");
    say(o.log, fmt::format("train: collecting {} with the model of round {} ({} trials) into {}",
                           name, round, protocol.trialCount(), path.string()));
    (void)collectOrReuse(protocol, path, o.jobs, o.progress, o.stop);
    files.push_back(path);
    names.push_back(name);
    result.collection_time += secondsSince(t2);
  }
  if (o.k_walks > 0) {
    const auto t3 = Clock::now();
    result.model = chooseByWalking(o, finalists);
    result.models_walked = finalists.size();
    result.selection_time = secondsSince(t3);
  }
  saveSlipModel(result.model, o.out);
  say(o.log, "train: -> " + o.out.string());
  return result;
}

}  // namespace foothold
