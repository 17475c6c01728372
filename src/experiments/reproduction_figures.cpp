#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/selection/score_table.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "reproduction_run.hpp"

namespace foothold::experiments_detail {

Ambiguity measureAmbiguity(const SampleSet& samples, const DecisionSurface& surface) {
  const TrainingPoints& tp = surface.trainingPoints();
  const int bins = std::max(tp.bins_per_axis, 1);
  const std::vector<CoefficientId>& inputs = surface.inputs();
  std::map<std::vector<int>, std::pair<double, std::size_t>> sums;
  std::vector<std::vector<int>> keys(samples.size());
  double total = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    std::vector<int> key(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const double width = (tp.upper[ii] - tp.lower[ii]) / bins;
      const double v = inputValue(samples.samples[s].k, inputs[i]);
      const int b = width > 0.0 ? static_cast<int>(std::floor((v - tp.lower[ii]) / width)) : 0;
      key[i] = std::clamp(b, 0, bins - 1);
    }
    auto& [sum, count] = sums[key];
    sum += samples.samples[s].slip;
    ++count;
    total += samples.samples[s].slip;
    keys[s] = std::move(key);
  }
  Ambiguity a;
  a.samples = samples.size();
  a.bins = sums.size();
  if (samples.size() < 2) return a;
  const double mean = total / static_cast<double>(samples.size());
  double within = 0.0, all = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& [sum, count] = sums[keys[s]];
    const double bin_mean = sum / static_cast<double>(count);
    const double slip = samples.samples[s].slip;
    within += (slip - bin_mean) * (slip - bin_mean);
    all += (slip - mean) * (slip - mean);
  }
  a.within_share = all > 0.0 ? within / all : 0.0;
  const double n = static_cast<double>(samples.size());
  a.within_sd =
      samples.size() > a.bins ? std::sqrt(within / (n - static_cast<double>(a.bins))) : 0.0;
  a.between_sd = std::sqrt(std::max(0.0, all - within) / n);
  return a;
}

WindowFigure windowFigure(const ReproductionPlan& plan, const LearnedSurface& best,
                          const std::filesystem::path& csv) {
  WindowFigure figure;
  figure.surface = best.variant.name;
  const EvaluationProtocol& e = plan.evaluation;
  const HeightGrid terrain =
      generateRoughTerrain(terrainGeometry(e.terrain_size), e.rough,
                           deriveSeed(e.seed, SeedStream::kEvaluationTerrain, 0));
  const HexapodModel model;
  const Eigen::Vector3d start = defaultStart(terrain, model, SimulationParams{});
  const Eigen::Vector2d foot = model.stance().feet[kLegLF];
  double roughest = -1.0;
  for (double dx = 0.0; dx <= e.distance + 1e-9; dx += 0.01) {
    const Eigen::Vector2d p(start.x() + foot.x() + dx, start.y() + foot.y());
    const std::optional<CellIndex> cell = cellContaining(terrain.geometry(), p);
    if (!cell) continue;
    const double k2 = coefficientK2(terrain, *cell);
    if (std::isfinite(k2) && k2 > roughest) {
      roughest = k2;
      figure.nominal = p;
    }
  }
  if (roughest < 0.0) return figure;
  const double touchdown = GaitParams{}.touchdown_angle;
  const Eigen::Vector3d f(std::cos(touchdown), 0.0, -std::sin(touchdown));
  SurfacePlanner selector(best.surface, e.selector);
  SelectionWorkspace workspace;
  const FootholdQuery query{.map = terrain, .nominal_xy = figure.nominal, .foot_direction = f};
  figure.choice = selector.choose(query, workspace);
  figure.cells = workspace.size() * workspace.size();
  writeScoreTable(csv, terrain.geometry(), workspace, figure.choice);
  figure.written = true;
  return figure;
}

std::vector<SurfaceLearningCurve> learningCurves(const ReproductionPlan& plan,
                                                 const Fig7PipelineResult& truth,
                                                 const std::filesystem::path& csv) {
  const CrossValidationOptions cv;  // as learnSurface validates
  std::vector<SurfaceLearningCurve> curves;
  for (const LearnedSurface& s : truth.surfaces) {
    if (!s.surface) continue;
    const SampleSet& samples = s.variant.data == CollectionStrategy::kRandom
                                   ? truth.random_samples
                                   : truth.primitive_samples;
    const std::size_t trials = countGroups(samples, cv.group_by);
    curves.push_back({s.variant.name, std::string(toString(s.variant.data)),
                      learningCurve(samples, s.variant.inputs, plan.learning.bins,
                                    plan.learning.fit, cv, learningCurveSizes(trials, cv.folds))});
  }
  // The CSV reader has no quoting: an error's commas and line breaks become
  // semicolons and spaces.
  const auto field = [](std::string text) {
    std::replace(text.begin(), text.end(), ',', ';');
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
  };
  writeFileAtomically(csv, [&](std::ostream& out) {
    out << "surface,data,trials,samples,rmse,r2,spearman,error\n";
    for (const SurfaceLearningCurve& curve : curves) {
      for (const LearningCurvePoint& p : curve.points) {
        const bool ok = p.error.empty();
        out << curve.surface << ',' << curve.data << ',' << p.groups << ',' << p.samples << ','
            << (ok ? formatNumber(p.quality.rmse) : "") << ','
            << (ok ? formatNumber(p.quality.r2) : "") << ','
            << (ok ? formatNumber(p.quality.spearman) : "") << ',' << field(p.error) << '\n';
      }
    }
  });
  return curves;
}

std::optional<std::size_t> bestSurface(const std::vector<LearnedSurface>& surfaces,
                                       const EvaluationResult& result) {
  std::optional<std::size_t> best;
  const ConditionSummary* best_summary = nullptr;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const LearnedSurface& s = surfaces[i];
    const ConditionSummary* c = result.find(s.variant.name);
    if (!s.surface || c == nullptr || c->runs == 0) continue;
    if (!best || c->falls < best_summary->falls ||
        (c->falls == best_summary->falls && c->mean_total_slip < best_summary->mean_total_slip)) {
      best = i;
      best_summary = c;
    }
  }
  return best;
}

}  // namespace foothold::experiments_detail
