// What one reproduction measured, stage by stage (private to the module).
//
// reproducePaper fills a ReproductionRun one stage at a time (reproduction.cpp);
// the paper's findings are decided from it (paper_findings.cpp), and the
// report is written from it (reproduction_report.cpp). Nothing here runs a
// simulation: the figures' computations on data already measured are in
// reproduction_figures.cpp.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/experiments/reproduction.hpp"
#include "foothold/learning/learning_curve.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/surface_planner.hpp"

namespace foothold::experiments_detail {

/// Wall time of each stage [s].
struct StageTimes {
  double collection = 0.0, evaluation = 0.0, sensor = 0.0, figures = 0.0, rocky = 0.0,
         gauntlet = 0.0;
};

/// Figs. 4/5: how ambiguous the point cloud is.
struct Ambiguity {
  double within_share = 0.0;  ///< within-bin sum of squares / total sum of squares
  double within_sd = 0.0;     ///< pooled within-bin standard deviation of slip
  double between_sd = 0.0;    ///< standard deviation of the bin means (sample-weighted)
  std::size_t bins = 0;
  std::size_t samples = 0;
};

/// Fig. 6: one scored window.
struct WindowFigure {
  Eigen::Vector2d nominal = Eigen::Vector2d::Zero();
  FootholdChoice choice;
  int cells = 0;
  std::string surface;
  bool written = false;
};

/// One surface's learning curve: held-out quality against training trials.
struct SurfaceLearningCurve {
  std::string surface;  ///< the variant's name
  std::string data;     ///< its data source ("random", "primitives")
  std::vector<LearningCurvePoint> points;
};

/// Everything the findings and the report read.
struct ReproductionRun {
  const ReproduceOptions& options;
  Fig7PipelineResult truth;                  ///< collection, surfaces, Fig. 7 on the true map
  std::optional<Fig7PipelineResult> sensor;  ///< Fig. 7 on the sensor's map
  std::optional<Ambiguity> ambiguity;        ///< of the primitives-K1K2 surface's bins
  std::optional<std::size_t> best_index;     ///< into truth.surfaces
  WindowFigure window;
  std::vector<SurfaceLearningCurve> learning_curves;  ///< of every fitted surface
  std::optional<RockyScenarioResult> rocky;
  std::string rocky_error;  ///< the divergence, when the rocky scenario has no result
  std::optional<GauntletResult> gauntlet;
  /// The shipped descriptor model the benchmark also walks with (`learned-model`;
  /// defaultLearnedModelPath()), when it could be loaded.
  std::shared_ptr<const SlipModel> shipped_model;
  std::filesystem::path shipped_model_path;
  StageTimes stages;
  std::vector<std::string> problems;
  double wall_time = 0.0;  ///< [s]

  explicit ReproductionRun(const ReproduceOptions& o) : options(o) {}
  [[nodiscard]] const ReproductionPlan& plan() const { return options.plan; }
  /// The surface with the fewest falls and then the least slip in Fig. 7, if any.
  [[nodiscard]] const LearnedSurface* best() const {
    return best_index ? &truth.surfaces[*best_index] : nullptr;
  }
};

/// Bins the samples as the surface's discretisation does and splits the
/// variance of slip into within- and between-bin parts.
[[nodiscard]] Ambiguity measureAmbiguity(const SampleSet& samples, const DecisionSurface& surface);

/// Scores the window around the roughest nominal foothold (largest K2 of the
/// nominal cell) of the left front leg along the first evaluation run's
/// straight walk with `best`, and writes its score table to `csv`.
[[nodiscard]] WindowFigure windowFigure(const ReproductionPlan& plan, const LearnedSurface& best,
                                        const std::filesystem::path& csv);

/// The learning curve of every surface of `truth` that could be fitted: the
/// surface's own learning (`plan.learning`) cross-validated as learnSurface
/// validates it, on draws of learningCurveSizes trials of its data; written
/// to `csv` (surface, data, trials, samples, rmse, r2, spearman, error).
[[nodiscard]] std::vector<SurfaceLearningCurve> learningCurves(const ReproductionPlan& plan,
                                                               const Fig7PipelineResult& truth,
                                                               const std::filesystem::path& csv);

/// The index of the best surface of `result` (see ReproductionRun::best).
[[nodiscard]] std::optional<std::size_t> bestSurface(const std::vector<LearnedSurface>& surfaces,
                                                     const EvaluationResult& result);

/// Each of the paper's findings with its verdict (findings.hpp).
[[nodiscard]] std::vector<Finding> paperFindings(const ReproductionRun& run);

/// DIR/report.json and DIR/report.md, atomically; returns report.md's path.
std::filesystem::path writeReproductionReport(const ReproductionRun& run,
                                              const std::vector<Finding>& findings);

}  // namespace foothold::experiments_detail
