// Speed of the viewer's drawing under Mesa's software renderer (llvmpipe,
// no GPU): replay of a 60 s recorded walk at 60 frames per second with all
// layers on, on a 400 × 400-cell terrain, drawn off-screen (EGL) at
// 1280 × 720 with 4× multisampling and read back, as `foothold render` does.
// Each benchmark iteration is one frame; the time advances 1/60 s per
// frame. Counters: fps (frames per wall second) and the run's length.
//
// The recording is a real walk (runWalk with record_scene) of at least 60 s
// simulated, made once before the benchmarks.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "foothold/harness/walk_run.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/viewer/offscreen_context.hpp"
#include "foothold/viewer/offscreen_render.hpp"
#include "foothold/viewer/scene_renderer.hpp"
#include "walk_bench_support.hpp"

namespace {

constexpr double kReplaySeconds = 60.0;
constexpr double kFps = 60.0;

const foothold::WalkRecording& recording() {
  static const foothold::WalkRecording r = [] {
    foothold::WalkSetup setup;
    foothold::TerrainRequest request;
    request.kind = foothold::TerrainKind::kRough;
    request.size = Eigen::Vector2d(1.995, 1.995);  // 400 × 400 cells of 5 mm
    request.seed = 3;
    setup.terrain = foothold::generateTerrain(request);
    setup.path = foothold::parseWalkPath(
        "forward 0.7; turn 90; forward 0.45; turn 90; forward 0.45; turn 90; forward 0.2");
    setup.planner = foothold::parsePlannerSpec("heuristic");
    setup.seed = 1;
    setup.record_trajectory = false;
    setup.record_scene = true;
    const foothold::WalkResult result = foothold::runWalk(setup);
    std::cerr << "viewer_bench: recorded walk of " << result.sim_time << " s, "
              << result.recording->frames.size() << " frames, " << result.recording->stances.size()
              << " stances, " << result.recording->searches.size() << " searches on a "
              << setup.terrain.geometry().rows << " x " << setup.terrain.geometry().cols
              << " terrain\n";
    if (result.sim_time < kReplaySeconds) {
      std::cerr << "viewer_bench: the walk is shorter than " << kReplaySeconds << " s\n";
      std::exit(1);
    }
    return *result.recording;
  }();
  return r;
}

void replay(benchmark::State& state, foothold::ColourLayer colour, bool overlays, int samples,
            int width = 1280, int height = 720, bool read_back = true) {
  const foothold::WalkRecording& rec = recording();
  foothold::OffscreenContext context(width, height, samples);
  foothold::SceneRenderer renderer(rec);
  foothold::SceneLayers layers;
  layers.colour = colour;
  layers.q_windows = layers.contacts = layers.slip_arrows = layers.trunk_path = overlays;
  foothold::OrbitCamera camera;
  const double t0 = rec.frames.front().time;
  long frame = 0;
  for (auto _ : state) {
    const double t = t0 + std::fmod(static_cast<double>(frame) / kFps, kReplaySeconds);
    foothold::followTrunk(camera, foothold::interpolateFrame(rec, t));
    context.bind();
    renderer.draw(rec, t, camera, layers, width, height);
    if (read_back) {
      const foothold::RgbImage image = context.read();
      benchmark::DoNotOptimize(image.rgb.data());
    } else {
      context.finish();
    }
    ++frame;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(context.rendererName());
}

// The full case: all layers (K2 colouring, Q windows, contacts, slip arrows, path).
void BM_ReplayAllLayers(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 4);
}
BENCHMARK(BM_ReplayAllLayers)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// Without multisampling: what the 4× costs.
void BM_ReplayAllLayersNoMsaa(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 0);
}
BENCHMARK(BM_ReplayAllLayersNoMsaa)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// Drawing only, as the window does (it swaps instead of reading back).
void BM_ReplayAllLayersNoReadBack(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 4, 1280, 720, false);
}
BENCHMARK(BM_ReplayAllLayersNoReadBack)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

void BM_ReplayAllLayersNoMsaaNoReadBack(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 0, 1280, 720, false);
}
BENCHMARK(BM_ReplayAllLayersNoMsaaNoReadBack)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

// A small image without multisampling: what the geometry (the 400 × 400
// terrain mesh) costs, with few pixels to fill.
void BM_ReplayAllLayersSmall(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 0, 320, 180);
}
BENCHMARK(BM_ReplayAllLayersSmall)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// Terrain and robot only.
void BM_ReplayTerrainAndRobot(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kHeight, false, 4);
}
BENCHMARK(BM_ReplayTerrainAndRobot)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// The full 60 s replay, every one of its 3600 frames (all layers).
void BM_ReplayFull60s(benchmark::State& state) {
  replay(state, foothold::ColourLayer::kK2, true, 4);
}
BENCHMARK(BM_ReplayFull60s)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(static_cast<long>(kReplaySeconds* kFps));

// What recording costs a walk: the same seeded walk with and without
// WalkSetup::record_scene (rough 400 × 400 terrain, heuristic planner).
void walk(benchmark::State& state, bool record) {
  foothold::WalkSetup setup;
  foothold::TerrainRequest request;
  request.kind = foothold::TerrainKind::kRough;
  request.size = Eigen::Vector2d(1.995, 1.995);
  request.seed = 3;
  setup.terrain = foothold::generateTerrain(request);
  setup.path = foothold::parseWalkPath("forward 0.3");
  setup.planner = foothold::parsePlannerSpec("heuristic");
  setup.seed = 1;
  setup.record_trajectory = false;
  setup.record_scene = record;
  foothold::bench::timeWalks(state, setup);
}
void BM_WalkWithoutRecording(benchmark::State& state) {
  walk(state, false);
}
BENCHMARK(BM_WalkWithoutRecording)->Unit(benchmark::kMillisecond)->Iterations(3);
void BM_WalkWithRecording(benchmark::State& state) {
  walk(state, true);
}
BENCHMARK(BM_WalkWithRecording)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
