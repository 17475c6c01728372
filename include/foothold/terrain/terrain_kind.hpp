// The names of the terrains foothold can generate.
//
// A TerrainKind selects one generator: flat ground, one of the seven ground
// primitives of docs/terrain.md, the random rough field the robot collects data
// on, the rocky mock-up of the paper's indoor terrain, or a flight of stairs.
// The spelling used on the command line and in files ("step-edge", "rocky")
// is the one toString returns and parseTerrainKind accepts.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace foothold {

/// Every terrain generator, by name.
enum class TerrainKind {
  kFlat,      ///< level ground at z = 0 ("flat")
  kSlope,     ///< ramp ("slope")
  kStepEdge,  ///< top of a cliff ("step-edge")
  kStepBase,  ///< foot of a cliff ("step-base")
  kHole,      ///< pit ("hole")
  kHill,      ///< bump ("hill")
  kRidge,     ///< roof-shaped crest ("ridge")
  kRough,     ///< random bumps of a few cm ("rough")
  kRocky,     ///< rocks up to 15 cm beside a walkable corridor ("rocky")
  kStairs,    ///< flight of steps ("stairs")
};

/// All kinds in declaration order.
inline constexpr std::array<TerrainKind, 10> kAllTerrainKinds{
    TerrainKind::kFlat,  TerrainKind::kSlope, TerrainKind::kStepEdge, TerrainKind::kStepBase,
    TerrainKind::kHole,  TerrainKind::kHill,  TerrainKind::kRidge,    TerrainKind::kRough,
    TerrainKind::kRocky, TerrainKind::kStairs};

/// The kind's name as used on the command line ("step-edge").
[[nodiscard]] std::string_view toString(TerrainKind kind) noexcept;

/// Parses a kind's name (exact, lower case). Throws InputError naming the
/// text and listing the valid names otherwise.
[[nodiscard]] TerrainKind parseTerrainKind(std::string_view name);

/// The valid names, comma-separated, for help texts and error messages.
[[nodiscard]] std::string terrainKindNames();

}  // namespace foothold
