// Terrain descriptors: what a foothold's surroundings look like beyond K1..K4.
//
// K1..K4 (Belter et al. 2010, §IV-C) see only the 3 × 3 cells around a
// candidate foothold, so a learned scorer cannot tell a cell on a flat
// plateau from one 1.5 cm before its edge. The descriptors below add what a
// foot of finite size meets nearby: the same roughness sums over 3 × 3, 5 × 5
// and 9 × 9 cells, the largest drop and rise within the foot's radius, 1.5 cm
// and 3 cm, the slope and roughness of a local plane fit, the distance to the
// nearest edge and the map's certainty. They are computed per cell, in a
// fixed, named order (descriptorNames()), so learners and table writers can
// use them as columns. docs/features.md ("Descriptors") gives the exact
// definitions, units and the rule for unknown (NaN) heights: a descriptor of
// a cell whose height is unknown, or of a cell outside the map, is NaN;
// unknown and off-map neighbours are skipped: the drop, rise and edge
// searches look at the known cells only, and the window means and the plane
// fit are taken over the known cells of their window while at least half of
// them are known (NaN otherwise), so that one shadow in a sensor map does not
// hide every foothold around it.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// The descriptors, in their fixed order (the column order of every output).
enum class Descriptor : int {
  kK1Mean3x3 = 0,  ///< mean of (z_c − z_n) over the 8 other cells of the 3 × 3 block [m]
  kK2Mean3x3,      ///< mean of |z_c − z_n| over the same cells [m]
  kK1Mean5x5,      ///< as kK1Mean3x3 over the 24 other cells of the 5 × 5 block [m]
  kK2Mean5x5,      ///< as kK2Mean3x3 over 5 × 5 [m]
  kK1Mean9x9,      ///< as kK1Mean3x3 over the 80 other cells of the 9 × 9 block [m]
  kK2Mean9x9,      ///< as kK2Mean3x3 over 9 × 9 [m]
  kDropFoot,       ///< z_c − lowest known height within the foot radius [m, ≥ 0]
  kRiseFoot,       ///< highest known height within the foot radius − z_c [m, ≥ 0]
  kDrop15mm,       ///< drop within 1.5 cm [m, ≥ 0]
  kRise15mm,       ///< rise within 1.5 cm [m, ≥ 0]
  kDrop30mm,       ///< drop within 3 cm [m, ≥ 0]
  kRise30mm,       ///< rise within 3 cm [m, ≥ 0]
  kSlope,          ///< slope of the least-squares plane over the plane window [rad, 0..π/2)
  kPlaneRms,       ///< RMS residual of that plane [m]
  kEdgeDistance,   ///< distance to the nearest cell differing by > the edge threshold [m]
  kCertainty,      ///< map certainty of the cell (0 without a certainty grid)
};

inline constexpr std::size_t kDescriptorCount = 16;

/// Column names in descriptor order: "k1_3x3", "k2_3x3", "k1_5x5", "k2_5x5",
/// "k1_9x9", "k2_9x9", "drop_foot", "rise_foot", "drop_r15mm", "rise_r15mm",
/// "drop_r30mm", "rise_r30mm", "slope", "plane_rms", "edge_distance",
/// "certainty".
[[nodiscard]] const std::array<std::string_view, kDescriptorCount>& descriptorNames() noexcept;

/// One cell's descriptors, indexed by static_cast<std::size_t>(Descriptor).
using DescriptorVector = std::array<double, kDescriptorCount>;

/// Parameters of the descriptors (the defaults suit 5 mm cells and the
/// simulated hexapod's foot).
struct TerrainDescriptorParams {
  double foot_radius = 0.008;       ///< radius of the first drop/rise disc [m], (0, 0.015]
  int plane_half_width = 2;         ///< plane fit over (2w+1)² cells, w in [1, 10]
  double edge_threshold = 0.015;    ///< height difference that makes an edge [m], (0, 1]
  double edge_max_distance = 0.04;  ///< edge search radius, reported when no edge [m], (0, 0.2]

  /// Throws InputError naming the first value out of range (or not finite).
  void validate() const;
};

/// Descriptors of one cell of `map`. `certainty` is optional (same geometry
/// as `map`, InputError otherwise). A cell outside the map gives all NaN.
/// Validates `params`. Allocates nothing.
[[nodiscard]] DescriptorVector computeDescriptors(const HeightGrid& map,
                                                  const CertaintyGrid* certainty, CellIndex cell,
                                                  const TerrainDescriptorParams& params = {});

/// Descriptors of a rows × cols block of map cells, struct of arrays: column
/// d holds values[d·rows·cols + r·cols + c] for map cell (first.row + r,
/// first.col + c). The block may reach off the map (those entries are NaN).
struct DescriptorBlock {
  CellIndex first;  ///< map cell of entry (0, 0)
  int rows = 0;
  int cols = 0;
  std::vector<double> values;

  [[nodiscard]] std::size_t cellCount() const noexcept {
    return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  }
  [[nodiscard]] std::span<const double> column(Descriptor d) const noexcept {
    return {values.data() + static_cast<std::size_t>(d) * cellCount(), cellCount()};
  }
  [[nodiscard]] double at(Descriptor d, int r, int c) const noexcept {
    return values[static_cast<std::size_t>(d) * cellCount() + static_cast<std::size_t>(r) * cols +
                  c];
  }
};

/// Scratch memory and offset tables for the block functions; reuse one per
/// thread so that repeated calls allocate nothing.
class DescriptorWorkspace {
 public:
  DescriptorWorkspace() = default;

  // Internal state (read by the implementation only).
  struct Offset {
    int di = 0;
    int dj = 0;
    double r2 = 0.0;  ///< di² + dj² [cells²]
  };
  TerrainDescriptorParams params_{};
  double resolution_ = 0.0;
  bool prepared_ = false;
  int pad_ = 0;  ///< cells of margin around a block
  /// Offsets within the largest disc or the edge radius, by distance (ties in
  /// raster order), grouped into levels of equal distance.
  std::vector<Offset> reach_;
  std::vector<std::size_t> level_end_;  ///< end in reach_ of each level
  std::vector<double> level_distance_;  ///< [m] each level's distance, at most the edge radius
  std::size_t edge_levels_ = 0;         ///< the first levels, within the edge radius
  std::array<std::size_t, 3> disc_levels_{};  ///< disc k holds the first disc_levels_[k] levels
  std::vector<std::size_t> range_end_;       ///< ends of the ranges of levels the edge search tests
  std::vector<double> padded_;               ///< heights of the block plus margin
  std::vector<double> row_out_;              ///< one row of every descriptor, padded
  std::ptrdiff_t stride_ = 0;                ///< row stride of padded_ the tables below use
  std::vector<std::ptrdiff_t> sum_offsets_;  ///< 9 × 9 window-sum offsets, level by level
  std::vector<std::ptrdiff_t> reach_offsets_;  ///< reach_ as offsets into padded_
  std::vector<std::ptrdiff_t> plane_offsets_;  ///< plane window, raster order
};

/// Descriptors of the block of `rows` × `cols` cells starting at `first`,
/// written into `out` (resized only when its shape changes). InputError on
/// an empty map, a certainty grid of another geometry, rows or cols < 1 or
/// invalid params.
void computeDescriptorBlock(const HeightGrid& map, const CertaintyGrid* certainty, CellIndex first,
                            int rows, int cols, const TerrainDescriptorParams& params,
                            DescriptorWorkspace& workspace, DescriptorBlock& out);

/// Every cell of the map (a block of the map's shape at (0, 0)).
void computeDescriptorMap(const HeightGrid& map, const CertaintyGrid* certainty,
                          const TerrainDescriptorParams& params, DescriptorWorkspace& workspace,
                          DescriptorBlock& out);

}  // namespace foothold
