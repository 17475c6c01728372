#include "foothold/terrain/terrain_family.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>

#include "family_scenes.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/terrain/rocky_terrain.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

using family_scenes::ParameterDraw;

// The paper's rocky walk (rocky_terrain.hpp, paperRockyPath) in walk-path syntax.
constexpr std::string_view kRockyPath = "forward 0.5; left 0.06; turn 45; forward 0.1";

// splitmix64's output function: a 64-bit mix in which every input bit
// changes about half of the output bits.
std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The seed of a scene's generator: the same seed gives unrelated streams in
// different families (FNV-1a of the name stays the same when the enumeration
// is reordered or extended).
std::uint64_t sceneSeed(TerrainFamily family, std::uint64_t seed) noexcept {
  return splitmix64(splitmix64(seed) ^ fnv1a64(toString(family)));
}

FamilyScene rockyScene(std::uint64_t seed) {
  // The paper's mock-up exactly as `foothold terrain --kind rocky` and the
  // rocky scenario build it: same geometry, parameters and seed.
  const GridGeometry geometry = terrainGeometry(defaultTerrainSize(TerrainKind::kRocky));
  RockyTerrain rocky = generateRockyTerrain(geometry, RockyTerrainParams{}, seed);
  FamilyScene scene;
  scene.heights = std::move(rocky.heights);
  scene.start = {rocky.start.x(), rocky.start.y(), rocky.start_heading};
  scene.path = std::string(kRockyPath);
  double tallest = 0.0;
  for (const Rock& rock : rocky.rocks)
    tallest = std::max(tallest, rock.height);
  scene.parameters.push_back({"rock_count", static_cast<double>(rocky.rocks.size())});
  scene.parameters.push_back({"tallest_rock_height", tallest});
  return scene;
}

}  // namespace

std::string_view toString(TerrainFamily family) noexcept {
  switch (family) {
    case TerrainFamily::kRough:
      return "rough";
    case TerrainFamily::kRocky:
      return "rocky";
    case TerrainFamily::kStonesShallow:
      return "stones-shallow";
    case TerrainFamily::kStonesDeep:
      return "stones-deep";
    case TerrainFamily::kRubble:
      return "rubble";
    case TerrainFamily::kBlocks:
      return "blocks";
    case TerrainFamily::kPits:
      return "pits";
    case TerrainFamily::kSlope:
      return "slope";
    case TerrainFamily::kStairs:
      return "stairs";
    case TerrainFamily::kMixed:
      return "mixed";
  }
  return "unknown";
}

TerrainFamily parseTerrainFamily(std::string_view name) {
  for (TerrainFamily family : kAllTerrainFamilies) {
    if (toString(family) == name) return family;
  }
  throw InputError("unknown terrain family '" + std::string(name) +
                   "' (valid families: " + terrainFamilyNames() + ")");
}

std::string terrainFamilyNames() {
  std::string names;
  for (TerrainFamily family : kAllTerrainFamilies) {
    if (!names.empty()) names += ", ";
    names += toString(family);
  }
  return names;
}

FamilyScene generateFamilyScene(TerrainFamily family, std::uint64_t seed) {
  FamilyScene scene;
  if (family == TerrainFamily::kRocky) {
    scene = rockyScene(seed);
  } else {
    std::mt19937_64 rng(sceneSeed(family, seed));
    ParameterDraw draw(rng, scene.parameters);
    scene.heights =
        family_scenes::drawFamilyGround(family, draw, family_scenes::sceneGeometry()).heights;
    scene.start = {family_scenes::kStartX, family_scenes::kStartY, 0.0};
    scene.path = std::string(family_scenes::kStraightPath);
  }
  scene.family = family;
  scene.seed = seed;
  return scene;
}

}  // namespace foothold
