#include "foothold/experiments/fig7_pipeline.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <system_error>

#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/harness/sample_collection.hpp"
#include "foothold/harness/sample_files.hpp"

namespace foothold {
namespace {

bool reusable(const CollectionProtocol& protocol, const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || !std::filesystem::exists(sampleSidecarPath(path), ec)) {
    return false;
  }
  try {
    const SampleFileInfo info = readSampleSidecar(path);
    return info.shards.complete() && nlohmann::json::parse(info.protocol) ==
                                         nlohmann::json::parse(protocolDescription(protocol));
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

double collectOrReuse(const CollectionProtocol& protocol, const std::filesystem::path& path,
                      int jobs, std::ostream* progress, const std::atomic<bool>* stop) {
  if (reusable(protocol, path)) return 0.0;
  CollectionOptions options;
  options.out = path;
  options.jobs = jobs;
  options.resume = true;
  options.stop = stop;
  ProgressLine line(progress, fmt::format("collect {}", toString(protocol.strategy)));
  options.progress = [&line](const CollectionProgress& p) {
    line.update(p.done, p.total, p.resumed, fmt::format("{} samples", p.samples));
  };
  const CollectionSummary s = collectSamples(protocol, options);
  line.finish();
  if (!s.complete) {
    throw InputError(
        fmt::format("collection of {} interrupted after {} of {} trials; run again to "
                    "resume from {}.journal",
                    toString(protocol.strategy), s.resumed + s.ran, s.trials, path.string()));
  }
  return s.wall_time;
}

Fig7PipelineResult runFig7Pipeline(const Fig7PipelineOptions& options) {
  options.evaluation.validate();
  createDirectories(options.out);
  Fig7PipelineResult result;

  // 1. Samples.
  const auto samplesFor = [&](const std::optional<std::filesystem::path>& given,
                              const CollectionProtocol& protocol) {
    if (given) return *given;
    const std::filesystem::path path =
        options.out / ("samples-" + std::string(toString(protocol.strategy)) + ".csv");
    result.collection_time +=
        collectOrReuse(protocol, path, options.jobs, options.progress, options.stop);
    return path;
  };
  result.samples_random = samplesFor(options.samples_random, options.random_protocol);
  result.samples_primitives = samplesFor(options.samples_primitives, options.primitive_protocol);

  // 2. The four surfaces.
  const std::vector<CoefficientId> all_inputs{CoefficientId::kK1, CoefficientId::kK2,
                                              CoefficientId::kK3};
  result.random_samples = loadSampleSet(result.samples_random, all_inputs);
  result.primitive_samples = loadSampleSet(result.samples_primitives, all_inputs);
  createDirectories(options.out / "surfaces");
  for (const SurfaceVariant& variant : paperSurfaceVariants()) {
    const SampleSet& samples = variant.data == CollectionStrategy::kRandom
                                   ? result.random_samples
                                   : result.primitive_samples;
    LearnedSurface learned = learnSurface(variant, samples, options.learning);
    if (learned.surface) learned.surface->save(options.out / "surfaces" / (variant.name + ".json"));
    result.surfaces.push_back(std::move(learned));
  }

  // 3. The comparison.
  ProgressLine line(options.progress,
                    fmt::format("evaluate ({} map)", toString(options.evaluation.map_source)));
  // Like the collections, the walks resume when the pipeline runs again
  // with the same directory after a stop or a kill.
  const EvaluationJournal journal{options.out / (options.stem + ".journal"), true};
  std::vector<EvaluationCondition> conditions = fig7Conditions(result.surfaces, options.evaluation);
  for (const EvaluationCondition& extra : options.extra_conditions) {
    for (const EvaluationCondition& c : conditions) {
      if (c.name == extra.name) {
        throw InputError("evaluation: a condition named '" + extra.name +
                         "' is there already; give the extra planner another name");
      }
    }
    conditions.push_back(extra);
  }
  result.evaluation = runEvaluation(
      conditions, options.evaluation, options.jobs,
      [&line](std::size_t done, std::size_t total) { line.update(done, total, 0, "walks"); },
      options.stop, journal);
  line.finish();
  writeEvaluation(result.evaluation, options.out, options.stem);
  if (!options.keep_journal) std::filesystem::remove(journal.path);

  // 4. The bar chart.
  if (options.plots) {
    const std::string problem =
        runPlot(*options.plots, {"fig7", "--csv", (options.out / (options.stem + ".csv")).string(),
                                 "--out", (options.out / (options.stem + ".png")).string()});
    if (!problem.empty()) result.problems.push_back(problem);
  }
  return result;
}

}  // namespace foothold
