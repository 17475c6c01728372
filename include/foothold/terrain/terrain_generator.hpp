// One entry point to every terrain generator, and the grid layout terrains use.
//
// A terrain of size W × H metres at resolution r has round(W/r) + 1 columns and
// round(H/r) + 1 rows, and cell (0, 0) is centred on `origin`: the cell centres
// run from origin to origin + (W, H), the samples of a height field of exactly
// that extent (the layout ODE's height fields use). With the default origin
// (0, 0) the terrain spans [0, W] × [0, H]; the robot starts near small x, mid-y.
//
// generateTerrain is what the `foothold terrain` command calls: it maps the few
// generic knobs of a TerrainRequest (height, yaw, centre, feature size) onto the
// parameter struct of the chosen generator, with that generator's defaults for
// whatever is unset, and refuses a knob the kind has no use for.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold {

/// Default cell side of generated terrains [m] (docs/design.md "Conventions").
inline constexpr double kDefaultTerrainResolution = 0.005;

/// The grid of a W × H m terrain (size = (W, H)) whose cell (0, 0) is centred on
/// `origin`: round(W/r) + 1 columns, round(H/r) + 1 rows. Throws InputError unless
/// the size is finite and at least one resolution on each axis, the resolution is
/// finite and positive, the origin finite and the cell count within kMaxGridCells.
[[nodiscard]] GridGeometry terrainGeometry(const Eigen::Vector2d& size,
                                           double resolution = kDefaultTerrainResolution,
                                           const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());

/// Midpoint between the first and the last cell centre [m].
[[nodiscard]] Eigen::Vector2d gridCentre(const GridGeometry& geometry) noexcept;

/// Default size (W, H) [m] of a kind: flat and rough 2 × 2 (ground to walk on),
/// the other primitives 0.5 × 0.5, rocky 1.5 × 1.5, stairs 2 × 1.
[[nodiscard]] Eigen::Vector2d defaultTerrainSize(TerrainKind kind) noexcept;

/// A terrain to generate. Unset knobs take the generator's defaults.
struct TerrainRequest {
  TerrainKind kind = TerrainKind::kFlat;
  /// (W, H) [m]; unset = defaultTerrainSize(kind).
  std::optional<Eigen::Vector2d> size;
  double resolution = kDefaultTerrainResolution;     ///< cell side [m]
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< centre of cell (0, 0) [m]
  /// Seed of the random kinds (rough, rocky); the others do not use it.
  std::uint64_t seed = 1;
  /// Primitive height h [m] (default 0.02, in [0, 0.04]), rough peak-to-peak
  /// amplitude (default 0.03) or stairs rise (default 0.03); not for rocky.
  std::optional<double> height;
  /// Primitive or stairs rotation [rad]; not for rough or rocky.
  std::optional<double> yaw;
  /// Primitive or stairs centre [m]; unset = gridCentre; not for rough or rocky.
  std::optional<Eigen::Vector2d> centre;
  /// Primitive size s [m] (ground_primitive.hpp), rough feature length (default
  /// 0.08) or stairs tread (default 0.10); not for rocky.
  std::optional<double> feature_size;
};

/// Generates the requested terrain. Throws InputError for a bad value or a knob
/// the kind does not take, naming it.
[[nodiscard]] HeightGrid generateTerrain(const TerrainRequest& request);

}  // namespace foothold
