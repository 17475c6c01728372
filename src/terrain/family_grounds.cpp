// The parameter ranges of the terrain families (terrain_family.hpp) and the
// ground each draws. The ranges are the benchmark's definition of a family;
// docs/terrain.md lists them. The order of the draws is part of a family's
// definition: changing it changes every scene of the family.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "family_scenes.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/terrain/block_field.hpp"
#include "foothold/terrain/bumpy_slope.hpp"
#include "foothold/terrain/pit_field.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/rubble_terrain.hpp"
#include "foothold/terrain/stairs_terrain.hpp"
#include "foothold/terrain/stepping_stones.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "portable_random.hpp"

namespace foothold::family_scenes {
namespace {

// Stairs: the first riser stands 0.20 m ahead of the start, so the bottom
// landing [0, 0.50) m holds the start posture (feet up to 0.18 m from the
// trunk centre); the down flight ends at least 0.05 m before the far edge.
constexpr double kStairsFirstRiser = kStartX + 0.20;  // [m]
constexpr double kStairsEndMargin = 0.05;             // [m]

// Two uniform draws in [low, high), recorded sorted: a sub-range of [low, high).
std::pair<double, double> drawSubRange(ParameterDraw& draw, std::string_view low_name,
                                       std::string_view high_name, double low, double high) {
  const double a = draw.raw(low, high);
  const double b = draw.raw(low, high);
  const auto range = std::minmax(a, b);
  draw.record(low_name, range.first);
  draw.record(high_name, range.second);
  return {range.first, range.second};
}

FamilyGround roughGround(ParameterDraw& draw, const GridGeometry& geometry) {
  RoughTerrainParams params;
  params.amplitude = draw.uniform("amplitude", 0.02, 0.04);
  params.feature_length = draw.uniform("feature_length", 0.06, 0.10);
  return {generateRoughTerrain(geometry, params, draw.seed())};
}

FamilyGround stonesGround(ParameterDraw& draw, const GridGeometry& geometry, bool deep) {
  SteppingStonesParams params;
  std::tie(params.side_min, params.side_max) =
      drawSubRange(draw, "stone_side_min", "stone_side_max", 0.04, 0.08);
  std::tie(params.gap_min, params.gap_max) = drawSubRange(draw, "gap_min", "gap_max", 0.01, 0.03);
  params.gap_depth =
      deep ? draw.uniform("gap_depth", 0.05, 0.06) : draw.uniform("gap_depth", 0.03, 0.04);
  params.top_amplitude = draw.uniform("top_amplitude", 0.01, 0.02);
  return {generateSteppingStones(geometry, params, draw.seed()).heights};
}

FamilyGround rubbleGround(ParameterDraw& draw, const GridGeometry& geometry) {
  RubbleParams params;
  params.diameter_min = 0.03;
  params.diameter_max = draw.uniform("diameter_max", 0.06, 0.09);
  params.coverage = draw.uniform("coverage", 0.6, 0.9);
  return {generateRubbleTerrain(geometry, params, draw.seed())};
}

FamilyGround blocksGround(ParameterDraw& draw, const GridGeometry& geometry) {
  BlockFieldParams params;  // sides 0.04–0.15 m, heights 0.01–0.04 m
  params.coverage = draw.uniform("coverage", 0.3, 0.6);
  params.rotated_fraction = draw.uniform("rotated_fraction", 0.0, 1.0);
  return {generateBlockField(geometry, params, draw.seed()).heights};
}

FamilyGround pitsGround(ParameterDraw& draw, const GridGeometry& geometry) {
  PitFieldParams params;  // diameters 0.02–0.04 m, walls of at least 5 mm between pits
  params.depth = draw.uniform("pit_depth", 0.02, 0.05);
  params.coverage = draw.uniform("coverage", 0.1, 0.3);
  return {generatePitField(geometry, params, draw.seed()).heights};
}

FamilyGround slopeGround(ParameterDraw& draw, const GridGeometry& geometry,
                         const GroundOptions& options) {
  BumpySlopeParams params;
  params.inclination = draw.uniform("slope_deg", 5.0, 15.0) * kRadiansPerDegree;
  // Walking uphill (downhill direction −x), downhill (+x), across (±y) or
  // diagonally (one of the four diagonals), each a quarter of the seeds.
  double direction_deg = 0.0;
  switch (draw.choose(0, options.slope_along_x_only ? 1 : 3)) {
    case 0:
      direction_deg = 180.0;
      break;
    case 1:
      direction_deg = 0.0;
      break;
    case 2:
      direction_deg = 90.0 + 180.0 * draw.choose(0, 1);
      break;
    default:
      direction_deg = 45.0 + 90.0 * draw.choose(0, 3);
      break;
  }
  draw.record("downhill_direction_deg", direction_deg);
  params.downhill_direction = direction_deg * kRadiansPerDegree;
  params.anchor = options.anchor;
  params.bumps = RoughTerrainParams{.amplitude = draw.uniform("bump_amplitude", 0.005, 0.015),
                                    .feature_length = 0.08,
                                    .octaves = 3,
                                    .persistence = 0.5};
  FamilyGround ground{generateBumpySlope(geometry, params, draw.seed())};
  ground.gradient_x = -std::tan(params.inclination) * std::cos(params.downhill_direction);
  return ground;
}

FamilyGround stairsGround(ParameterDraw& draw, const GridGeometry& geometry) {
  const int steps = draw.uniformInt("steps", 2, 4);
  const double rise = draw.uniform("rise", 0.015, 0.03);
  const double landing = draw.uniform("top_landing", 0.10, 0.20);
  // The longest tread that still fits both flights and the landing.
  const double far_x = geometry.origin.x() + (geometry.cols - 1) * geometry.resolution;
  const double room = far_x - kStairsEndMargin - kStairsFirstRiser - landing;
  const double tread = draw.uniform("tread", 0.08, std::min(0.15, room / (2.0 * steps)));
  const double flight = steps * tread;
  const double mid_y = gridCentre(geometry).y();

  StairsParams up;
  up.rise = rise;
  up.tread = tread;
  up.steps = steps;
  up.yaw = 0.0;
  up.centre = Eigen::Vector2d(kStairsFirstRiser + 0.5 * flight, mid_y);
  StairsParams down = up;
  down.yaw = std::numbers::pi;
  down.centre = Eigen::Vector2d(kStairsFirstRiser + 1.5 * flight + landing, mid_y);

  // Up then down: the lower of the two flights.
  FamilyGround ground{generateStairsTerrain(geometry, up)};
  const HeightGrid descent = generateStairsTerrain(geometry, down);
  for (std::size_t k = 0; k < descent.values().size(); ++k) {
    ground.heights.values()[k] = std::min(ground.heights.values()[k], descent.values()[k]);
  }
  return ground;
}

}  // namespace

GridGeometry sceneGeometry() {
  return terrainGeometry({kSceneLength, kSceneWidth});
}

double ParameterDraw::uniform(std::string_view name, double low, double high) {
  const double value = portable_random::uniform(rng_, low, high);
  record(name, value);
  return value;
}

int ParameterDraw::uniformInt(std::string_view name, int low, int high) {
  const int value = portable_random::uniformInt(rng_, low, high);
  record(name, value);
  return value;
}

double ParameterDraw::raw(double low, double high) {
  return portable_random::uniform(rng_, low, high);
}

int ParameterDraw::choose(int low, int high) {
  return portable_random::uniformInt(rng_, low, high);
}

void ParameterDraw::record(std::string_view name, double value) {
  out_.push_back({prefix_ + std::string(name), value});
}

FamilyGround drawFamilyGround(TerrainFamily family, ParameterDraw& draw,
                              const GridGeometry& geometry, const GroundOptions& options) {
  switch (family) {
    case TerrainFamily::kRough:
      return roughGround(draw, geometry);
    case TerrainFamily::kStonesShallow:
      return stonesGround(draw, geometry, false);
    case TerrainFamily::kStonesDeep:
      return stonesGround(draw, geometry, true);
    case TerrainFamily::kRubble:
      return rubbleGround(draw, geometry);
    case TerrainFamily::kBlocks:
      return blocksGround(draw, geometry);
    case TerrainFamily::kPits:
      return pitsGround(draw, geometry);
    case TerrainFamily::kSlope:
      return slopeGround(draw, geometry, options);
    case TerrainFamily::kStairs:
      return stairsGround(draw, geometry);
    case TerrainFamily::kMixed:
      return {drawMixedGround(draw, geometry)};
    case TerrainFamily::kRocky:
      break;
  }
  throw InputError("terrain family '" + std::string(toString(family)) +
                   "' has no ground of the common scene layout");
}

}  // namespace foothold::family_scenes
