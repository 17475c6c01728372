// Speed of the mapping module: fusing stripe frames into the elevation map
// (CAS filter and plain mean), the online map's frame and refresh for the
// planners (with and without the smoothed heights of K1..K4), and simulating one
// sensor frame by ray casting.
//
// The frames are real sensor output: the default structured-light sensor
// carried at walking speed over the rocky terrain generator's default field,
// recorded once and replayed, so the map sees the same cell pattern (a stripe
// sweeping forward, the window scrolling) as in `foothold scan`.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/online_terrain_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

struct RecordedRun {
  HeightGrid terrain;
  std::vector<Eigen::Isometry3d> trunk_poses;
  std::vector<std::vector<Eigen::Vector3d>> points;
  std::vector<Eigen::Vector3d> cameras;
  std::size_t total_points = 0;
};

// 500 frames along the centre line of the default rocky field, 2 mm apart
// (0.05 m/s at 25 Hz), trunk origin 6 cm above the ground (Ragno).
const RecordedRun& recordedRun() {
  static const RecordedRun run = [] {
    RecordedRun r;
    TerrainRequest request;
    request.kind = TerrainKind::kRocky;
    r.terrain = generateTerrain(request);
    const HeightfieldRaycaster caster(r.terrain);
    const StructuredLightSensor sensor{StructuredLightSensorParams{}};
    std::mt19937_64 rng(1);
    SensorFrame frame;
    const double y = r.terrain.geometry().origin.y() + 0.5 * r.terrain.geometry().extent().y();
    for (int k = 0; k < 500; ++k) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(0.1 + 0.002 * k, y, 0.06);
      sensor.scan(caster, pose, rng, frame);
      r.trunk_poses.push_back(pose);
      r.points.push_back(frame.points);
      r.cameras.push_back(frame.camera_position);
      r.total_points += frame.points.size();
    }
    return r;
  }();
  return run;
}

void integrateRun(benchmark::State& state, MapFilter filter) {
  const RecordedRun& run = recordedRun();
  ElevationMapParams params;
  params.filter = filter;
  params.resolution = run.terrain.resolution();
  ElevationMap map(params, run.trunk_poses.front().translation().head<2>(),
                   run.terrain.geometry().origin);
  for (auto _ : state) {
    map.clear();  // 200 × 200 cells: about 1 % of one pass
    for (std::size_t k = 0; k < run.points.size(); ++k) {
      map.moveTo(run.trunk_poses[k].translation().head<2>());
      benchmark::DoNotOptimize(map.integrate(run.points[k], run.cameras[k]));
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * run.total_points));
  state.counters["points_per_frame"] =
      static_cast<double>(run.total_points) / static_cast<double>(run.points.size());
  state.counters["frames"] = static_cast<double>(run.points.size());
}

void BM_IntegrateCas(benchmark::State& state) {
  integrateRun(state, MapFilter::kCas);
}
void BM_IntegratePlainMean(benchmark::State& state) {
  integrateRun(state, MapFilter::kNone);
}
BENCHMARK(BM_IntegrateCas)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IntegratePlainMean)->Unit(benchmark::kMillisecond);

// A frame into the online map and the refresh of the planners' snapshot
// (and of the smoothed heights of K1..K4) after it, as a walk does when it
// plans after every frame: the cost of the smoothing is the difference.
void refreshRun(benchmark::State& state, CoefficientSmoothing smoothing) {
  const RecordedRun& run = recordedRun();
  ElevationMapParams params;
  params.resolution = run.terrain.resolution();
  params.coefficient_smoothing = smoothing;
  for (auto _ : state) {
    state.PauseTiming();
    OnlineTerrainMap map(params, run.terrain.geometry(),
                         run.trunk_poses.front().translation().head<2>());
    state.ResumeTiming();
    for (std::size_t k = 0; k < run.points.size(); ++k) {
      map.integrateFrame(run.points[k], run.cameras[k], run.trunk_poses[k].translation().head<2>());
      map.refresh();
    }
    benchmark::DoNotOptimize(map.height().values().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * run.points.size()));
}
void BM_OnlineMapFrameAndRefresh_Unsmoothed(benchmark::State& state) {
  refreshRun(state, CoefficientSmoothing::kNone);
}
void BM_OnlineMapFrameAndRefresh_Binomial3(benchmark::State& state) {
  refreshRun(state, CoefficientSmoothing::kBinomial3);
}
BENCHMARK(BM_OnlineMapFrameAndRefresh_Unsmoothed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnlineMapFrameAndRefresh_Binomial3)->Unit(benchmark::kMillisecond);

// One sensor frame (200 rays: march, refine, camera line of sight, noise).
void BM_SensorFrame(benchmark::State& state) {
  const RecordedRun& run = recordedRun();
  const HeightfieldRaycaster caster(run.terrain);
  const StructuredLightSensor sensor{StructuredLightSensorParams{}};
  std::mt19937_64 rng(2);
  SensorFrame frame;
  std::size_t k = 0;
  for (auto _ : state) {
    sensor.scan(caster, run.trunk_poses[k], rng, frame);
    benchmark::DoNotOptimize(frame.points.data());
    k = (k + 1) % run.trunk_poses.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sensor.params().points_per_stripe,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SensorFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
