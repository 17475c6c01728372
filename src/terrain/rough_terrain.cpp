#include "foothold/terrain/rough_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform01;

// One octave: lattice values and the map from grid coordinates to lattice
// coordinates.
struct Octave {
  double cells_per_node = 1.0;  // grid cells per lattice spacing
  double offset_x = 0.0;        // lattice coordinates of cell (0, 0)
  double offset_y = 0.0;
  int nodes_x = 0;
  int nodes_y = 0;
  double weight = 0.0;
  std::vector<double> values;  // nodes_y × nodes_x, row-major
};

double fade(double t) noexcept {
  return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
}

double sampleOctave(const Octave& octave, int row, int col) noexcept {
  const double gx = octave.offset_x + col / octave.cells_per_node;
  const double gy = octave.offset_y + row / octave.cells_per_node;
  const int ix = std::min(static_cast<int>(gx), octave.nodes_x - 2);
  const int iy = std::min(static_cast<int>(gy), octave.nodes_y - 2);
  const double tx = fade(gx - ix);
  const double ty = fade(gy - iy);
  const double* row0 = octave.values.data() + static_cast<std::size_t>(iy) * octave.nodes_x;
  const double* row1 = row0 + octave.nodes_x;
  const double bottom = row0[ix] + tx * (row0[ix + 1] - row0[ix]);
  const double top = row1[ix] + tx * (row1[ix + 1] - row1[ix]);
  return bottom + ty * (top - bottom);
}

}  // namespace

void RoughTerrainParams::validate() const {
  if (!std::isfinite(amplitude) || amplitude <= 0.0 || amplitude > 0.5) {
    throw InputError("rough terrain: amplitude must be in (0, 0.5] m, got " +
                     formatNumber(amplitude));
  }
  if (!std::isfinite(feature_length) || feature_length <= 0.0) {
    throw InputError("rough terrain: feature length must be a positive number of metres, got " +
                     formatNumber(feature_length));
  }
  if (octaves < 1 || octaves > 8) {
    throw InputError("rough terrain: octaves must be in [1, 8], got " + std::to_string(octaves));
  }
  if (!std::isfinite(persistence) || persistence <= 0.0 || persistence > 1.0) {
    throw InputError("rough terrain: persistence must be in (0, 1], got " +
                     formatNumber(persistence));
  }
}

HeightGrid generateRoughTerrain(const GridGeometry& geometry, const RoughTerrainParams& params,
                                std::uint64_t seed) {
  params.validate();
  geometry.validate();

  // Lattices are laid out and filled before any cell is touched, octave by
  // octave in row-major order, so the draw sequence depends only on the
  // geometry and the parameters.
  std::mt19937_64 rng(seed);
  std::vector<Octave> octaves(static_cast<std::size_t>(params.octaves));
  double weight_sum = 0.0;
  double spacing = params.feature_length;
  double weight = 1.0;
  for (Octave& octave : octaves) {
    octave.cells_per_node = spacing / geometry.resolution;
    octave.offset_x = uniform01(rng);
    octave.offset_y = uniform01(rng);
    const double span_x = octave.offset_x + (geometry.cols - 1) / octave.cells_per_node;
    const double span_y = octave.offset_y + (geometry.rows - 1) / octave.cells_per_node;
    if ((span_x + 2.0) * (span_y + 2.0) > static_cast<double>(kMaxGridCells)) {
      throw InputError("rough terrain: feature length " + formatNumber(params.feature_length) +
                       " m with " + std::to_string(params.octaves) +
                       " octaves needs a lattice of more than " + std::to_string(kMaxGridCells) +
                       " nodes over this grid");
    }
    octave.nodes_x = static_cast<int>(span_x) + 2;
    octave.nodes_y = static_cast<int>(span_y) + 2;
    octave.values.resize(static_cast<std::size_t>(octave.nodes_x) * octave.nodes_y);
    for (double& value : octave.values)
      value = uniform01(rng);
    octave.weight = weight;
    weight_sum += weight;
    spacing *= 0.5;
    weight *= params.persistence;
  }

  HeightGrid grid(geometry, 0.0);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j) {
      double sum = 0.0;
      for (const Octave& octave : octaves)
        sum += octave.weight * sampleOctave(octave, i, j);
      const double value = sum / weight_sum;
      grid(i, j) = value;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }

  // Rescale onto [0, amplitude] so the parameter is the exact peak-to-peak
  // height of what is generated, not a loose bound.
  const double range = high - low;
  for (double& z : grid.values()) {
    z = range > 0.0 ? std::clamp((z - low) / range, 0.0, 1.0) * params.amplitude : 0.0;
  }
  return grid;
}

}  // namespace foothold
