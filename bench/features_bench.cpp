// Speed of the terrain coefficients K1..K4 (targets on one core: one
// 15 × 15 window under 2 µs; a whole 400 × 400 map at ≥ 50 M cells/s) and of
// the terrain descriptors (whole 400 × 400 map at ≥ 50 M cells/s; a 15 × 15
// window well under 10 µs).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"

namespace {

constexpr unsigned kSeed = 11;

// Rough terrain at the default 5 mm cells: gentle undulation plus
// centimetre-scale noise, so the neighbourhoods are not degenerate.
foothold::HeightGrid roughMap(int rows, int cols) {
  foothold::GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = 0.005;
  g.origin = {-1.0, -1.0};
  foothold::HeightGrid map(g);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      map(i, j) = 0.03 * std::sin(0.05 * i) * std::cos(0.07 * j) + noise(rng);
    }
  }
  return map;
}

const Eigen::Vector3d kInclined{0.3, 0.2, -1.0};
const Eigen::Vector3d kVertical{0.0, 0.0, -1.0};

void BM_Window15(benchmark::State& state, const Eigen::Vector3d& foot_direction) {
  const foothold::HeightGrid map = roughMap(400, 400);
  foothold::FeatureWindow window;
  window.resize(15);
  // Walk the nominal foothold over the map so the window does not sit in cache
  // lines the previous iteration left hot in the same place.
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> coordinate(-0.9, 0.9);
  std::vector<Eigen::Vector2d> nominals(256);
  for (auto& n : nominals)
    n = {coordinate(rng), coordinate(rng)};
  std::size_t next = 0;
  for (auto _ : state) {
    foothold::computeWindowCoefficients(map, nominals[next], foot_direction, window);
    next = (next + 1) % nominals.size();
    benchmark::DoNotOptimize(window.k3.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 15 * 15);
}
BENCHMARK_CAPTURE(BM_Window15, inclined_foot, kInclined);
BENCHMARK_CAPTURE(BM_Window15, vertical_foot, kVertical);

void BM_WholeMap400(benchmark::State& state, const Eigen::Vector3d& foot_direction) {
  const foothold::HeightGrid map = roughMap(400, 400);
  foothold::CoefficientMaps out;
  foothold::computeMapCoefficients(map, foot_direction, {0.0, 0.0}, out);  // allocate once
  for (auto _ : state) {
    foothold::computeMapCoefficients(map, foot_direction, {0.0, 0.0}, out);
    benchmark::DoNotOptimize(out.k3.values().data());
    benchmark::ClobberMemory();
  }
  // items/s = cells/s.
  state.SetItemsProcessed(state.iterations() * 400 * 400);
}
BENCHMARK_CAPTURE(BM_WholeMap400, inclined_foot, kInclined)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WholeMap400, vertical_foot, kVertical)->Unit(benchmark::kMicrosecond);

void BM_SingleCell(benchmark::State& state) {
  const foothold::HeightGrid map = roughMap(400, 400);
  int col = 1;
  for (auto _ : state) {
    auto k = foothold::computeCoefficients(map, {200, col}, kInclined, {0.0, 0.0});
    benchmark::DoNotOptimize(k);
    col = col == 398 ? 1 : col + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SingleCell);

enum class DescriptorGround { kRough, kFlat, kShadowed };

// The descriptors' benchmark ground: `flat` is the edge search's worst case
// (no edge anywhere, so every cell searches the whole 4 cm disc);
// `shadowed` is the rough map with unknown patches of 3 × 6 cells at 0.5 %
// of the cells (about 8 % unknown), as a sensor's shadows leave them, so
// that many neighbourhoods are incomplete.
foothold::HeightGrid descriptorGround(DescriptorGround ground) {
  foothold::HeightGrid map = roughMap(400, 400);
  if (ground == DescriptorGround::kFlat) map.fill(0.01);
  if (ground == DescriptorGround::kShadowed) {
    std::mt19937 rng(kSeed + 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < map.rows(); ++i) {
      for (int j = 0; j < map.cols(); ++j) {
        if (unit(rng) >= 0.005) continue;
        for (int di = 0; di < 3 && i + di < map.rows(); ++di)
          for (int dj = 0; dj < 6 && j + dj < map.cols(); ++dj)
            map(i + di, j + dj) = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  return map;
}

// The whole descriptor set over a 400 × 400 map (items/s = cells/s).
void BM_DescriptorsWholeMap400(benchmark::State& state, DescriptorGround ground) {
  const foothold::HeightGrid map = descriptorGround(ground);
  foothold::DescriptorWorkspace workspace;
  foothold::DescriptorBlock out;
  const foothold::TerrainDescriptorParams params;
  foothold::computeDescriptorMap(map, nullptr, params, workspace, out);  // allocate once
  for (auto _ : state) {
    foothold::computeDescriptorMap(map, nullptr, params, workspace, out);
    benchmark::DoNotOptimize(out.values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 400 * 400);
}
BENCHMARK_CAPTURE(BM_DescriptorsWholeMap400, rough, DescriptorGround::kRough)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DescriptorsWholeMap400, flat, DescriptorGround::kFlat)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DescriptorsWholeMap400, shadowed, DescriptorGround::kShadowed)
    ->Unit(benchmark::kMicrosecond);

// Descriptors of a 15 × 15 window (the selection window) at random places.
void BM_DescriptorsWindow15(benchmark::State& state, DescriptorGround ground) {
  const foothold::HeightGrid map = descriptorGround(ground);
  foothold::DescriptorWorkspace workspace;
  foothold::DescriptorBlock out;
  const foothold::TerrainDescriptorParams params;
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<int> corner(0, 400 - 15);
  std::vector<foothold::CellIndex> firsts(256);
  for (auto& f : firsts)
    f = {corner(rng), corner(rng)};
  foothold::computeDescriptorBlock(map, nullptr, firsts[0], 15, 15, params, workspace, out);
  std::size_t next = 0;
  for (auto _ : state) {
    foothold::computeDescriptorBlock(map, nullptr, firsts[next], 15, 15, params, workspace, out);
    next = (next + 1) % firsts.size();
    benchmark::DoNotOptimize(out.values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 15 * 15);
}
BENCHMARK_CAPTURE(BM_DescriptorsWindow15, rough, DescriptorGround::kRough);
BENCHMARK_CAPTURE(BM_DescriptorsWindow15, flat, DescriptorGround::kFlat);
BENCHMARK_CAPTURE(BM_DescriptorsWindow15, shadowed, DescriptorGround::kShadowed);

void BM_DescriptorsSingleCell(benchmark::State& state) {
  const foothold::HeightGrid map = roughMap(400, 400);
  int col = 10;
  for (auto _ : state) {
    auto d = foothold::computeDescriptors(map, nullptr, {200, col});
    benchmark::DoNotOptimize(d);
    col = col == 390 ? 10 : col + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DescriptorsSingleCell);

}  // namespace

BENCHMARK_MAIN();
