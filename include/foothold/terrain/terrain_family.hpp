// Terrain families: seeded generators of whole walking scenes for the
// terrain-family benchmark (`foothold gauntlet`, docs/gauntlet.md).
//
// A family is a kind of ground a legged robot meets — stepping stones,
// rubble, blocks, pits, slopes, stairs, the paper's rough field and rocky
// mock-up, and a mix of them. Each seed draws the family's parameters from
// documented ranges (stone size, gap width and depth, slope angle, …) and
// then the terrain itself, so a benchmark over many seeds covers the family,
// not one instance of it. A scene carries what a walk needs: the height
// field, the robot's start pose and the path to walk, in the syntax of
// control/walk_path.hpp. The ground around the start is the family's own
// ground unless the family documents otherwise: the start posture has to
// find its footholds there like any other step.
//
// Every random number comes from one std::mt19937_64 seeded from the family
// and the seed; the same family and seed give a bit-identical scene.
//
// Layout: every family but rocky is a 1.4 m (x) × 1.0 m grid at 5 mm, cell
// (0, 0) at the origin; the robot starts at (0.30, 0.50) heading +x and walks
// "forward 0.6", so the start and the end of the path are at least 0.3 m from
// every edge. Only the stairs level the start area: their bottom landing
// runs from x = 0 to the first riser at x = 0.50 m (0.5 m of level ground,
// 0.2 m ahead of the start). Rocky is the paper's mock-up exactly as
// generateRockyTerrain builds it with its defaults (1.5 × 1.5 m, seeded with
// the scene's seed itself), starting 0.25 m in from the low-x edge at mid-y
// with the paper's path "forward 0.5; left 0.06; turn 45; forward 0.1".
//
// What each seed draws (uniform; [m] unless stated), in this order:
// - rough: amplitude [0.02, 0.04] peak-to-peak, feature_length [0.06, 0.10]
//   (rough_terrain.hpp, 3 octaves).
// - rocky: nothing beyond the rock layout; records rock_count and
//   tallest_rock_height (rocky_terrain.hpp: 184 rocks, the tallest 0.15 m).
// - stones-shallow / stones-deep (stepping_stones.hpp): stone_side_min ≤
//   stone_side_max, two draws in [0.04, 0.08] sorted; gap_min ≤ gap_max, two
//   draws in [0.01, 0.03] sorted; gap_depth below the mean stone top [0.03,
//   0.04] (shallow) or [0.05, 0.06] (deep); top_amplitude [0.01, 0.02].
// - rubble (rubble_terrain.hpp): diameter_max [0.06, 0.09] (diameters from
//   0.03), coverage [0.6, 0.9]; heights 0.3–0.5 of the diameter.
// - blocks (block_field.hpp): coverage [0.3, 0.6], rotated_fraction [0, 1];
//   sides 0.04–0.15, heights 0.01–0.04 per block.
// - pits (pit_field.hpp): pit_depth [0.02, 0.05], coverage [0.1, 0.3];
//   diameters 0.02–0.04 per pit.
// - slope (bumpy_slope.hpp): slope_deg [5, 15]; downhill_direction_deg, a
//   quarter of the seeds each: 180 (the walk goes uphill), 0 (downhill), 90
//   or 270 (across), 45, 135, 225 or 315 (diagonal); bump_amplitude [0.005,
//   0.015]. The plane passes through z = 0 at the start.
// - stairs (stairs_terrain.hpp, two flights): steps {2, 3, 4}, rise [0.015,
//   0.03], top_landing [0.10, 0.20], tread [0.08, min(0.15, (0.85 −
//   top_landing) / (2·steps))], so both flights end 0.05 m before the edge.
// - mixed: band_count {3, 4, 5}; per band K = 1, 2, …: "bandK.family" (the
//   index of its family in kAllTerrainFamilies), "bandK.x_min",
//   "bandK.x_max", then that family's own parameters as "bandK.<name>". The
//   bands' families are distinct, drawn from rough, stones-shallow,
//   stones-deep, rubble, blocks, pits and slope (a band's slope runs along
//   ±x only); the inner boundaries lie between x = 0.37 and 0.88 m, on the
//   walk.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Every terrain family, by name.
enum class TerrainFamily {
  kRough,          ///< the paper's random rough field ("rough")
  kRocky,          ///< the paper's rocky mock-up, with its path ("rocky")
  kStonesShallow,  ///< stepping stones, gaps 1–3 cm wide and 3–4 cm deep ("stones-shallow")
  kStonesDeep,     ///< stepping stones, gaps 1–3 cm wide and 5–6 cm deep ("stones-deep")
  kRubble,         ///< dense rubble of rounded rocks up to ~9 cm across ("rubble")
  kBlocks,         ///< flat-topped blocks 1–4 cm high ("blocks")
  kPits,           ///< flat ground with foot-sized pits ("pits")
  kSlope,          ///< a 5–15° incline with bumps ("slope")
  kStairs,         ///< a flight of stairs up, then down ("stairs")
  kMixed,          ///< patches of the other families along the path ("mixed")
};

/// All families in declaration order.
inline constexpr std::array<TerrainFamily, 10> kAllTerrainFamilies{
    TerrainFamily::kRough,      TerrainFamily::kRocky,  TerrainFamily::kStonesShallow,
    TerrainFamily::kStonesDeep, TerrainFamily::kRubble, TerrainFamily::kBlocks,
    TerrainFamily::kPits,       TerrainFamily::kSlope,  TerrainFamily::kStairs,
    TerrainFamily::kMixed};

/// The family's name as used on the command line ("stones-deep").
[[nodiscard]] std::string_view toString(TerrainFamily family) noexcept;

/// Parses a family's name (exact, lower case). InputError naming the text
/// and listing the valid names otherwise.
[[nodiscard]] TerrainFamily parseTerrainFamily(std::string_view name);

/// The valid names, comma-separated, for help texts and error messages.
[[nodiscard]] std::string terrainFamilyNames();

/// One drawn parameter of a scene, for reports and tests.
struct FamilyParameter {
  std::string name;  ///< with its unit where not SI, e.g. "gap_depth" [m], "slope_deg"
  double value = 0.0;
};

/// A generated walking scene.
struct FamilyScene {
  TerrainFamily family = TerrainFamily::kRough;
  std::uint64_t seed = 0;
  HeightGrid heights;  ///< complete (no NaN), metres, cell (0, 0) at the origin (0, 0)
  /// Start pose of the trunk centre: x, y [m] and yaw [rad].
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  /// The path to walk from the start, in walk-path syntax ("forward 0.6").
  std::string path;
  /// The parameters this seed drew, in a fixed order per family.
  std::vector<FamilyParameter> parameters;
};

/// Generates the scene of `family` for `seed`. Deterministic.
[[nodiscard]] FamilyScene generateFamilyScene(TerrainFamily family, std::uint64_t seed);

}  // namespace foothold
