#include "foothold/terrain/terrain_kind.hpp"

#include "foothold/core/error.hpp"

namespace foothold {

std::string_view toString(TerrainKind kind) noexcept {
  switch (kind) {
    case TerrainKind::kFlat:
      return "flat";
    case TerrainKind::kSlope:
      return "slope";
    case TerrainKind::kStepEdge:
      return "step-edge";
    case TerrainKind::kStepBase:
      return "step-base";
    case TerrainKind::kHole:
      return "hole";
    case TerrainKind::kHill:
      return "hill";
    case TerrainKind::kRidge:
      return "ridge";
    case TerrainKind::kRough:
      return "rough";
    case TerrainKind::kRocky:
      return "rocky";
    case TerrainKind::kStairs:
      return "stairs";
  }
  return "unknown";
}

TerrainKind parseTerrainKind(std::string_view name) {
  for (TerrainKind kind : kAllTerrainKinds) {
    if (toString(kind) == name) return kind;
  }
  throw InputError("unknown terrain kind '" + std::string(name) +
                   "' (valid kinds: " + terrainKindNames() + ")");
}

std::string terrainKindNames() {
  std::string names;
  for (TerrainKind kind : kAllTerrainKinds) {
    if (!names.empty()) names += ", ";
    names += toString(kind);
  }
  return names;
}

}  // namespace foothold
