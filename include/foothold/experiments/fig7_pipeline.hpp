// Fig. 7 from end to end: samples → four surfaces → the comparison walks.
//
// What `foothold evaluate` and `foothold reproduce` run: take the sample
// files given, or collect them (into OUT/samples-<strategy>.csv, reusing a
// complete file of the same protocol there and resuming an interrupted
// one), learn the four surfaces of paperSurfaceVariants() and save them as
// OUT/surfaces/<name>.json (loadable by `foothold walk --planner` and
// `foothold score --surface`), walk every condition (fig7_evaluation.hpp),
// write OUT/<stem>.csv and OUT/<stem>.json, and draw OUT/<stem>.png.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "foothold/experiments/fig7_evaluation.hpp"
#include "foothold/experiments/plot_tool.hpp"
#include "foothold/harness/collection_protocol.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold {

/// Options of the pipeline.
struct Fig7PipelineOptions {
  std::filesystem::path out;  ///< output directory (created)
  /// Sample files to learn from; unset = collect with the protocol below.
  std::optional<std::filesystem::path> samples_random, samples_primitives;
  CollectionProtocol random_protocol = defaultCollectionProtocol(CollectionStrategy::kRandom);
  CollectionProtocol primitive_protocol =
      defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  LearningParams learning;
  EvaluationProtocol evaluation;
  /// Conditions walked after the paper's (fig7Conditions), e.g. the shipped
  /// descriptor model; their names must differ from every other condition's.
  std::vector<EvaluationCondition> extra_conditions;
  std::string stem = "fig7";         ///< names of the result files
  int jobs = 0;                      ///< worker threads; 0 = one per core
  std::ostream* progress = nullptr;  ///< progress lines (a terminal), or nullptr
  /// Interrupts a collection or the evaluation; their journals (the
  /// samples' OUT.journal, OUT/<stem>.journal) are kept, and running the
  /// pipeline again with the same `out` resumes them.
  const std::atomic<bool>* stop = nullptr;
  /// Leave OUT/<stem>.journal after the results are written (it is removed
  /// by default): a caller running several stages keeps every stage's walks
  /// until the whole run is done, then removes the journal itself.
  bool keep_journal = false;
  std::optional<PlotTool> plots;  ///< unset = no figure
};

/// What the pipeline produced.
struct Fig7PipelineResult {
  std::filesystem::path samples_random, samples_primitives;  ///< the files learned from
  /// Those files as learned from (inputs K1, K2, K3), kept for the figures
  /// and the learning curves so that no stage reads them again.
  SampleSet random_samples, primitive_samples;
  std::vector<LearnedSurface> surfaces;  ///< paperSurfaceVariants() order
  EvaluationResult evaluation;
  std::vector<std::string> problems;  ///< figures that could not be drawn, in words
  double collection_time = 0.0;       ///< wall time spent collecting [s]
};

/// Runs the pipeline. InputError for bad options or sample files, and when
/// a collection is interrupted (its journal is kept: run again to resume).
[[nodiscard]] Fig7PipelineResult runFig7Pipeline(const Fig7PipelineOptions& options);

/// Collects `protocol` into `path` unless a complete file of the same
/// protocol is there already (then it is reused); resumes a journal left by
/// an interrupted run. Returns the wall time spent [s]. InputError when interrupted.
double collectOrReuse(const CollectionProtocol& protocol, const std::filesystem::path& path,
                      int jobs, std::ostream* progress, const std::atomic<bool>* stop);

}  // namespace foothold
