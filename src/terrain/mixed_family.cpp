// The mixed family: the path crosses bands of other families' grounds.
//
// The scene is cut across x into 3 to 5 bands. The first holds the start
// (the ground under the start posture is the first band's), the inner
// boundaries are spread evenly over x ∈ [0.40, 0.85] m and each jittered by
// up to ±0.03 m, so the 0.6 m walk from x = 0.30 m crosses every band. Each
// band is a different family, drawn without replacement from rough, both
// stepping-stone families, rubble, blocks, pits and slope; the stairs need
// more room than a band (two flights and a landing) and rocky has its own
// layout, so neither is a band. A band's ground is the family's ground with
// freshly drawn parameters, recorded under "bandK." (K = 1, 2, …). A slope
// band rises or falls along +x only, starting at the level where the previous
// band ends, and the bands after it carry on from its far end, so the bands
// meet along whole edges and only the families' own features make steps.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "family_scenes.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold::family_scenes {
namespace {

constexpr std::array kBandFamilies{TerrainFamily::kRough,      TerrainFamily::kStonesShallow,
                                   TerrainFamily::kStonesDeep, TerrainFamily::kRubble,
                                   TerrainFamily::kBlocks,     TerrainFamily::kPits,
                                   TerrainFamily::kSlope};

constexpr int kMinBands = 3;
constexpr int kMaxBands = 5;
constexpr double kFirstBoundary = 0.40;   // [m]
constexpr double kLastBoundary = 0.85;    // [m]
constexpr double kBoundaryJitter = 0.03;  // [m]

double familyIndex(TerrainFamily family) {
  for (std::size_t k = 0; k < kAllTerrainFamilies.size(); ++k) {
    if (kAllTerrainFamilies[k] == family) return static_cast<double>(k);
  }
  return -1.0;
}

}  // namespace

HeightGrid drawMixedGround(ParameterDraw& draw, const GridGeometry& geometry) {
  const int bands = draw.uniformInt("band_count", kMinBands, kMaxBands);
  const double low_x = geometry.origin.x();
  const double high_x = low_x + (geometry.cols - 1) * geometry.resolution;
  std::vector<double> edges{low_x};
  for (int k = 1; k < bands; ++k) {
    const double even = kFirstBoundary + (k - 1) * (kLastBoundary - kFirstBoundary) / (bands - 2);
    edges.push_back(even + draw.raw(-kBoundaryJitter, kBoundaryJitter));
  }
  edges.push_back(high_x);

  std::vector<TerrainFamily> remaining(kBandFamilies.begin(), kBandFamilies.end());
  std::vector<TerrainFamily> families;
  for (int k = 0; k < bands; ++k) {
    const int pick = draw.choose(0, static_cast<int>(remaining.size()) - 1);
    families.push_back(remaining[static_cast<std::size_t>(pick)]);
    remaining.erase(remaining.begin() + pick);
  }

  HeightGrid heights(geometry, 0.0);
  const double mid_y = gridCentre(geometry).y();
  double level = 0.0;
  int column = 0;
  for (int k = 0; k < bands; ++k) {
    const std::string prefix = "band" + std::to_string(k + 1) + ".";
    draw.record(prefix + "family", familyIndex(families[k]));
    draw.record(prefix + "x_min", edges[k]);
    draw.record(prefix + "x_max", edges[k + 1]);
    ParameterDraw band_draw = draw.nested(prefix);
    const GroundOptions options{.anchor = {edges[k], mid_y}, .slope_along_x_only = true};
    const FamilyGround ground = drawFamilyGround(families[k], band_draw, geometry, options);
    // Columns whose centre lies in [x_min, x_max); the last band keeps the far edge.
    for (; column < geometry.cols; ++column) {
      const double x = low_x + column * geometry.resolution;
      if (k + 1 < bands && x >= edges[k + 1]) break;
      for (int i = 0; i < geometry.rows; ++i)
        heights(i, column) = level + ground.heights(i, column);
    }
    level += ground.gradient_x * (edges[k + 1] - edges[k]);
  }
  return heights;
}

}  // namespace foothold::family_scenes
