// The seven ground primitives the robot learns on (docs/design.md "Ground primitives", paper §V-A).
//
// A primitive is a closed-form height profile p(x, y) defined around a centre
// point and rotated by a yaw about it, so that a foot placed near the centre
// lands on the interesting part (the edge, the pit, the crest). In the local
// frame u = cos(yaw)·dx + sin(yaw)·dy, v = −sin(yaw)·dx + cos(yaw)·dy, with
// (dx, dy) the offset from the centre [m], and with h the height and s the
// characteristic size of the primitive:
//
//   flat       p = 0
//   slope      p = h · clamp(u/s + 1/2, 0, 1)        ramp of run s rising along yaw
//   step-edge  p = h if u < s, else 0                 centre on top, edge at u = s
//   step-base  p = 0 if u < s, else h                 centre at the foot, wall at u = s
//   hole       p = −h if r ≤ s, else 0                cylindrical pit of radius s
//   hill       p = h · (1 + cos(π r/s)) / 2 if r < s  raised-cosine bump of radius s
//   ridge      p = h · max(0, 1 − 2|u|/s)             roof of base width s, crest through the
//   centre
//
// (r = √(u² + v²)). Every line feature (slope contours, edges, the ridge
// crest) runs along v, perpendicular to the yaw direction. Points lying on a
// step edge or a pit rim (within 1e-9 m) count as beyond the edge / inside the
// pit, so grid-aligned cases do not depend on rounding. docs/terrain.md has
// the defaults and the reasons for them.
//
// stampPrimitive places one primitive into an existing terrain under a point,
// changing only the cells within a footprint radius of the centre: this is the
// hook of the simulator's primitive protocol, which puts a primitive under each
// nominal foothold of the robot.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold {

/// The seven ground primitives.
enum class PrimitiveKind { kFlat, kSlope, kStepEdge, kStepBase, kHole, kHill, kRidge };

/// The seven primitives in the order of docs/terrain.md.
inline constexpr std::array<PrimitiveKind, 7> kGroundPrimitives{
    PrimitiveKind::kFlat, PrimitiveKind::kSlope, PrimitiveKind::kStepEdge, PrimitiveKind::kStepBase,
    PrimitiveKind::kHole, PrimitiveKind::kHill,  PrimitiveKind::kRidge};

/// Largest primitive height [m]: the paper varies h over 0..4 cm in 1 cm steps.
inline constexpr double kMaxPrimitiveHeight = 0.04;

/// Default radius of the region stampPrimitive changes [m]: covers the 7.5 × 7.5 cm
/// foothold window (half-diagonal 5.3 cm) plus the one-cell ring K1..K3 read.
inline constexpr double kDefaultFootprintRadius = 0.06;

/// The primitive's name, the same as its TerrainKind's ("step-edge").
[[nodiscard]] std::string_view toString(PrimitiveKind kind) noexcept;
/// The TerrainKind that generates a grid of this primitive.
[[nodiscard]] TerrainKind toTerrainKind(PrimitiveKind kind) noexcept;
/// The primitive a terrain kind stands for, or nullopt for rough, rocky, stairs.
[[nodiscard]] std::optional<PrimitiveKind> toPrimitiveKind(TerrainKind kind) noexcept;

/// Default characteristic size s [m]: slope run 0.08, step edge offset 0.01,
/// hole radius 0.02, hill radius 0.04, ridge base width 0.06; flat has none (0).
[[nodiscard]] double defaultPrimitiveSize(PrimitiveKind kind) noexcept;

/// How a stamped primitive combines with the terrain already there.
enum class StampMode {
  kAdd,      ///< z ← z + p: the primitive rides on the existing ground
  kReplace,  ///< z ← base_height + p: the footprint is levelled first
};

/// One primitive: what, how high, which way, where, how large.
struct PrimitiveSpec {
  PrimitiveKind kind = PrimitiveKind::kFlat;
  /// Feature height h [m] (the depth for a hole), in [0, kMaxPrimitiveHeight].
  double height = 0.02;
  /// Rotation about the centre [rad], counter-clockwise from +x; any finite value.
  double yaw = 0.0;
  /// Centre point [m] in the grid's frame.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  /// Characteristic size s [m] (> 0); unset = defaultPrimitiveSize(kind).
  std::optional<double> size;
  /// stampPrimitive changes only cells whose centre lies within this distance of
  /// `centre` [m] (> 0; +infinity = the whole grid). Ignored by generatePrimitiveTerrain.
  double footprint_radius = kDefaultFootprintRadius;
  /// How stampPrimitive combines the profile with the existing heights.
  StampMode mode = StampMode::kAdd;
  /// Ground level under the profile for kReplace and generatePrimitiveTerrain [m].
  double base_height = 0.0;

  /// Throws InputError naming the field when a value is out of range or not finite.
  void validate() const;
  /// `size` if set, else the kind's default [m].
  [[nodiscard]] double effectiveSize() const noexcept;
};

/// The profile p at `xy` [m] (relative to the ground level, footprint ignored).
/// Validate the spec first; an invalid spec gives an unspecified value.
[[nodiscard]] double primitiveProfile(const PrimitiveSpec& spec,
                                      const Eigen::Vector2d& xy) noexcept;

/// A grid of `geometry` holding base_height + p at every cell (no footprint).
/// Throws InputError for an invalid spec or geometry.
[[nodiscard]] HeightGrid generatePrimitiveTerrain(const GridGeometry& geometry,
                                                  const PrimitiveSpec& spec);

/// Places the primitive into `grid`: every cell whose centre lies within
/// footprint_radius of the centre takes z + p (kAdd) or base_height + p
/// (kReplace); no other cell changes. The footprint may extend past the grid
/// or miss it entirely. In kAdd mode unknown (NaN) cells stay unknown.
/// Throws InputError for an invalid spec.
void stampPrimitive(HeightGrid& grid, const PrimitiveSpec& spec);

}  // namespace foothold
