// Speed of the terrain generators: whole terrains as the experiments build
// them, and one primitive stamp as the primitive protocol does per trial.
#include <benchmark/benchmark.h>

#include "foothold/terrain/ground_primitive.hpp"
#include "foothold/terrain/rocky_terrain.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace {

using namespace foothold;

void BM_RoughTerrain2x2m(benchmark::State& state) {
  const GridGeometry geometry = terrainGeometry({2.0, 2.0});
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(generateRoughTerrain(geometry, {}, seed++));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(geometry.cellCount()));
}
BENCHMARK(BM_RoughTerrain2x2m)->Unit(benchmark::kMillisecond);

void BM_RockyTerrainDefault(benchmark::State& state) {
  const GridGeometry geometry = terrainGeometry(defaultTerrainSize(TerrainKind::kRocky));
  const RockyTerrainParams params;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(generateRockyTerrain(geometry, params, seed++));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(geometry.cellCount()));
}
BENCHMARK(BM_RockyTerrainDefault)->Unit(benchmark::kMillisecond);

void BM_PrimitiveTerrain(benchmark::State& state) {
  const GridGeometry geometry = terrainGeometry({0.5, 0.5});
  PrimitiveSpec spec;
  spec.kind = static_cast<PrimitiveKind>(state.range(0));
  spec.yaw = 0.3;
  spec.centre = gridCentre(geometry);
  for (auto _ : state)
    benchmark::DoNotOptimize(generatePrimitiveTerrain(geometry, spec));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(geometry.cellCount()));
  state.SetLabel(std::string(toString(spec.kind)));
}
BENCHMARK(BM_PrimitiveTerrain)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

// One stamp with the default 6 cm footprint into a 2 x 2 m terrain: the cost
// the primitive protocol pays per foot and trial (the grid is not copied).
void BM_StampPrimitive(benchmark::State& state) {
  HeightGrid grid(terrainGeometry({2.0, 2.0}), 0.0);
  PrimitiveSpec spec;
  spec.kind = PrimitiveKind::kHill;
  spec.centre = {1.0, 1.0};
  spec.mode = StampMode::kReplace;
  for (auto _ : state) {
    stampPrimitive(grid, spec);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_StampPrimitive);

}  // namespace

BENCHMARK_MAIN();
