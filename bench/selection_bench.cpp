// Speed of decision-surface evaluation and foothold selection.
//
// The surface is a degree-3 polynomial in K1, K2, K3 (20 terms) fitted to
// samples drawn from the benchmark map itself, so that the cells are inside
// its training bounds. The map is 400 × 400 cells of 5 mm of smooth bumps
// plus roughness. Per-window figures include the K1..K4 computation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/selection/baseline_planners.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/selection/surface_planner.hpp"

namespace {

using namespace foothold;

constexpr int kMapCells = 400;
const Eigen::Vector3d kFootDirection(0.2, 0.0, -1.0);

HeightGrid roughMap() {
  GridGeometry g;
  g.rows = kMapCells;
  g.cols = kMapCells;
  g.resolution = 0.005;
  HeightGrid map(g);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double x = c * g.resolution;
      const double y = r * g.resolution;
      map(r, c) = 0.02 * std::sin(x * 25.0) * std::cos(y * 19.0) + noise(rng);
    }
  }
  return map;
}

const HeightGrid& benchMap() {
  static const HeightGrid map = roughMap();
  return map;
}

std::shared_ptr<const DecisionSurface> benchSurface() {
  static const std::shared_ptr<const DecisionSurface> surface = [] {
    const HeightGrid& map = benchMap();
    CoefficientMaps k;
    computeMapCoefficients(map, kFootDirection, Eigen::Vector2d(1.0, 1.0), k);
    SampleSet samples;
    std::mt19937_64 rng(9);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (int r = 0; r < map.rows(); ++r) {
      for (int c = 0; c < map.cols(); ++c) {
        const TerrainCoefficients t{k.k1(r, c), k.k2(r, c), k.k3(r, c), 0.0};
        if (std::isnan(t.k1) || std::isnan(t.k3)) continue;
        samples.samples.push_back(
            {t, 0.05 + 2.0 * t.k2 + 0.5 * std::abs(t.k1) + 0.02 * (3.2 - t.k3) + noise(rng)});
      }
    }
    return std::make_shared<const DecisionSurface>(DecisionSurface::fit(
        discretiseSamples(samples, parseInputList("K1,K2,K3"), {10}), FitOptions{3}));
  }();
  return surface;
}

// Nominal footholds spread over the map's interior, so that successive
// windows read different memory.
std::vector<Eigen::Vector2d> nominals() {
  std::vector<Eigen::Vector2d> out;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(0.1, 1.9);
  for (int i = 0; i < 256; ++i)
    out.emplace_back(coordinate(rng), coordinate(rng));
  return out;
}

void BM_SurfaceEvaluate(benchmark::State& state) {
  const auto surface = benchSurface();
  const TrainingPoints& p = surface->trainingPoints();
  std::vector<TerrainCoefficients> points;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    points.push_back({p.x(i, 0), p.x(i, 1), p.x(i, 2), 0.0});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(surface->evaluate(points[i]));
    i = i + 1 == points.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("degree 3, K1,K2,K3 (20 terms)");
}
BENCHMARK(BM_SurfaceEvaluate);

void BM_FeatureWindowOnly(benchmark::State& state) {
  const HeightGrid& map = benchMap();
  const auto targets = nominals();
  FeatureWindow window;
  window.resize(15);
  std::size_t i = 0;
  for (auto _ : state) {
    computeWindowCoefficients(map, targets[i], kFootDirection, window);
    benchmark::DoNotOptimize(window.k3.data());
    i = (i + 1) % targets.size();
  }
  state.SetItemsProcessed(state.iterations() * 225);
  state.SetLabel("15x15 K1..K4, items = cells");
}
BENCHMARK(BM_FeatureWindowOnly);

void BM_SelectWindow(benchmark::State& state, FootholdPlanner& planner) {
  const HeightGrid& map = benchMap();
  const auto targets = nominals();
  SelectionWorkspace workspace;
  workspace.resize(planner.windowSize());
  std::size_t i = 0;
  int found = 0;
  for (auto _ : state) {
    const FootholdChoice choice = planner.choose(
        {.map = map, .nominal_xy = targets[i], .foot_direction = kFootDirection}, workspace);
    found += choice.found ? 1 : 0;
    benchmark::DoNotOptimize(choice);
    i = (i + 1) % targets.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
  state.SetLabel("15x15 window incl. features, items = windows");
}

void BM_SelectWindowLearned(benchmark::State& state) {
  SurfacePlanner planner(benchSurface());
  BM_SelectWindow(state, planner);
}
BENCHMARK(BM_SelectWindowLearned);

// Times planner.choose over the benchmark's nominal footholds, with the
// query that `query_at(nominal)` builds.
template <typename QueryAt>
void timeChoices(benchmark::State& state, FootholdPlanner& planner, const QueryAt& query_at) {
  const auto targets = nominals();
  SelectionWorkspace workspace;
  workspace.resize(planner.windowSize());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.choose(query_at(targets[i]), workspace));
    i = (i + 1) % targets.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SelectWindowLearnedWithReachability(benchmark::State& state) {
  // A cheap stand-in for an IK test: a sphere of reach around a hip point.
  SurfacePlanner planner(benchSurface());
  const ReachabilityPredicate within_reach = [](const Eigen::Vector3d& foot) {
    return (foot - Eigen::Vector3d(foot.x() + 0.01, foot.y(), 0.1)).squaredNorm() < 0.2 * 0.2;
  };
  const HeightGrid& map = benchMap();
  timeChoices(state, planner, [&](const Eigen::Vector2d& nominal) {
    return FootholdQuery{.map = map,
                         .nominal_xy = nominal,
                         .foot_direction = kFootDirection,
                         .reachable = &within_reach};
  });
}
BENCHMARK(BM_SelectWindowLearnedWithReachability);

// The learned selector on a mapped terrain: the query carries the map's
// certainty and inferred layers, as the online map gives them (every cell
// certain enough but one in 50 too uncertain, one in 100 inferred).
void BM_SelectWindowLearnedWithMapLayers(benchmark::State& state) {
  SurfacePlanner planner(benchSurface());
  const HeightGrid& map = benchMap();
  CertaintyGrid certainty(map.geometry(), 15);
  Grid<std::uint8_t> inferred(map.geometry(), 0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const int cell = r * map.cols() + c;
      if (cell % 50 == 7) certainty(r, c) = 1;
      if (cell % 100 == 31) inferred(r, c) = 1;
    }
  }
  timeChoices(state, planner, [&](const Eigen::Vector2d& nominal) {
    return FootholdQuery{.map = map,
                         .nominal_xy = nominal,
                         .foot_direction = kFootDirection,
                         .certainty = &certainty,
                         .inferred = &inferred};
  });
  state.SetLabel("15x15 window, certainty and inferred layers");
}
BENCHMARK(BM_SelectWindowLearnedWithMapLayers);

// The descriptor selector with the shipped model (15 descriptors + K3,
// hinge basis): descriptors of the window block plus the model per cell.
void BM_SelectWindowDescriptorModel(benchmark::State& state) {
  const std::filesystem::path shipped =
      std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "models" / "learned.json";
  SlipModelPlanner planner(std::make_shared<const SlipModel>(loadSlipModel(shipped)));
  BM_SelectWindow(state, planner);
}
BENCHMARK(BM_SelectWindowDescriptorModel);

// The descriptor selector with boosted trees of the `train --basis
// boosted-trees` defaults (200 trees of depth 4) over the shipped model's
// inputs, grown at start-up on synthetic rows: the trees' cost per window.
void BM_SelectWindowBoostedTrees(benchmark::State& state) {
  SlipDataset data;
  for (std::string_view name : descriptorNames()) {
    if (name != "certainty") data.input_names.emplace_back(name);
  }
  data.input_names.emplace_back("K3");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t r = 0; r < 5000; ++r) {
    double sum = 0.0;
    for (std::size_t i = 0; i < data.dims(); ++i) {
      const double x = 0.02 * unit(rng);
      data.inputs.push_back(x);
      sum += (i % 3 == 0 ? x * x * 400.0 : x);
    }
    data.slip.push_back(sum + 0.05 * unit(rng));
    data.source_rows.push_back(r);
  }
  SlipModelOptions options;
  options.basis = SlipBasisKind::kBoostedTrees;
  SlipModelPlanner planner(std::make_shared<const SlipModel>(SlipModel::fit(data, options)));
  BM_SelectWindow(state, planner);
}
BENCHMARK(BM_SelectWindowBoostedTrees);

void BM_SelectWindowHeuristic(benchmark::State& state) {
  HeuristicPlanner planner;
  BM_SelectWindow(state, planner);
}
BENCHMARK(BM_SelectWindowHeuristic);

void BM_SelectWindowRandom(benchmark::State& state) {
  RandomPlanner planner({}, 1);
  BM_SelectWindow(state, planner);
}
BENCHMARK(BM_SelectWindowRandom);

void BM_WholeMapScore(benchmark::State& state) {
  // K1..K4 of all 160 000 cells, then Q = P + 8·K4 and the bounds test for each.
  const HeightGrid& map = benchMap();
  const auto surface = benchSurface();
  CoefficientMaps k;
  HeightGrid q(map.geometry());
  const Eigen::Vector2d nominal(1.0, 1.0);
  const std::size_t n = map.geometry().cellCount();
  for (auto _ : state) {
    computeMapCoefficients(map, kFootDirection, nominal, k);
    const double* k1 = k.k1.values().data();
    const double* k2 = k.k2.values().data();
    const double* k3 = k.k3.values().data();
    const double* k4 = k.k4.values().data();
    double* out = q.values().data();
    surface->evaluateColumns({k1, k2, k3, k4}, n, out);
    for (std::size_t i = 0; i < n; ++i) {
      const TerrainCoefficients t{k1[i], k2[i], k3[i], k4[i]};
      out[i] =
          surface->inBounds(t) ? out[i] + 8.0 * t.k4 : std::numeric_limits<double>::quiet_NaN();
    }
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.SetLabel("400x400 map incl. features, items = cells");
}
BENCHMARK(BM_WholeMapScore)->Unit(benchmark::kMillisecond);

void BM_WholeMapEvaluateOnly(benchmark::State& state) {
  const HeightGrid& map = benchMap();
  const auto surface = benchSurface();
  CoefficientMaps k;
  computeMapCoefficients(map, kFootDirection, Eigen::Vector2d(1.0, 1.0), k);
  HeightGrid q(map.geometry());
  const std::size_t n = map.geometry().cellCount();
  for (auto _ : state) {
    surface->evaluateColumns(
        {k.k1.values().data(), k.k2.values().data(), k.k3.values().data(), nullptr}, n,
        q.values().data());
    benchmark::DoNotOptimize(q.values().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.SetLabel("400x400 map, P only (evaluateColumns), items = cells");
}
BENCHMARK(BM_WholeMapEvaluateOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
