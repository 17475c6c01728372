// Private to the terrain module: the scene layout shared by the terrain
// families and the draws of each family's parameters, used by the scenes of
// single families (terrain_family.cpp) and by the mixed family, whose bands
// are grounds of the other families (mixed_family.cpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold::family_scenes {

/// Scene layout of every family but rocky: 1.4 m along x by 1.0 m, start at
/// (0.30, 0.50) heading +x, 0.6 m straight ahead.
inline constexpr double kSceneLength = 1.4;  // [m] along x
inline constexpr double kSceneWidth = 1.0;   // [m] along y
inline constexpr double kStartX = 0.30;      // [m]
inline constexpr double kStartY = 0.50;      // [m]
inline constexpr double kPathLength = 0.6;   // [m]
inline constexpr std::string_view kStraightPath = "forward 0.6";

/// The grid of the 1.4 × 1.0 m scenes at the default 5 mm resolution.
[[nodiscard]] GridGeometry sceneGeometry();

/// Draws parameters from a scene's generator and records each, in draw
/// order, under `prefix` + its name.
class ParameterDraw {
 public:
  ParameterDraw(std::mt19937_64& rng, std::vector<FamilyParameter>& out, std::string prefix = "")
      : rng_(rng), out_(out), prefix_(std::move(prefix)) {}

  /// Uniform in [low, high), recorded.
  double uniform(std::string_view name, double low, double high);
  /// Uniform integer in [low, high], recorded.
  int uniformInt(std::string_view name, int low, int high);
  /// Uniform in [low, high), not recorded (recorded otherwise, e.g. sorted).
  double raw(double low, double high);
  /// Uniform integer in [low, high], not recorded (a choice recorded otherwise).
  int choose(int low, int high);
  /// Records a value that is not a plain uniform draw.
  void record(std::string_view name, double value);
  /// A seed for a generator's own std::mt19937_64.
  std::uint64_t seed() { return rng_(); }
  /// The same generator, recording under `prefix` + name.
  [[nodiscard]] ParameterDraw nested(const std::string& prefix) const {
    return {rng_, out_, prefix_ + prefix};
  }

 private:
  std::mt19937_64& rng_;
  std::vector<FamilyParameter>& out_;
  std::string prefix_;
};

/// Options of a family's ground inside another scene.
struct GroundOptions {
  /// Where a slope's plane passes through z = 0 [m].
  Eigen::Vector2d anchor{kStartX, kStartY};
  /// Slope only uphill or downhill along +x (the mixed family's bands, which
  /// must meet their neighbours along whole band edges).
  bool slope_along_x_only = false;
};

/// A family's ground over a scene grid.
struct FamilyGround {
  HeightGrid heights;
  /// dz/dx of the ground's underlying plane (a slope's, else 0): the rise
  /// the mixed family carries into the next band.
  double gradient_x = 0.0;
};

/// Draws the parameters of `family` (any but rocky) and generates its ground
/// over `geometry`.
[[nodiscard]] FamilyGround drawFamilyGround(TerrainFamily family, ParameterDraw& draw,
                                            const GridGeometry& geometry,
                                            const GroundOptions& options = {});

/// The mixed family's ground: bands across x of other families' grounds.
[[nodiscard]] HeightGrid drawMixedGround(ParameterDraw& draw, const GridGeometry& geometry);

}  // namespace foothold::family_scenes
