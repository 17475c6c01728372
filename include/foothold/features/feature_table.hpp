// The features table of a height map: what `foothold features` writes.
//
// One CSV line per cell, i,j,x,y,z,K1,K2,K3,K4, then the terrain
// descriptors in descriptorNames() order when given, "nan" where a value is
// undefined, every number in its shortest round-trip form (core/csv_table.hpp)
// so the table reads back bit for bit. The file is streamed in blocks and
// appears atomically (docs/features.md).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/grid/grid.hpp"

namespace foothold {

/// Smallest and largest defined (non-NaN) value of a column.
struct ValueRange {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  std::size_t defined = 0;  ///< values that are not NaN
  void add(double v) noexcept {
    if (v != v) return;  // NaN
    low = v < low ? v : low;
    high = v > high ? v : high;
    ++defined;
  }
};

/// What the written table holds.
struct FeatureTableStats {
  std::array<ValueRange, 4> coefficients;  ///< K1..K4
  std::size_t all_defined = 0;             ///< cells with K1..K4 all defined
};

/// Writes the table of `map` with its coefficient maps `k` (same geometry)
/// and, when not null, `descriptors` (over the whole map) to `path`.
/// InputError when the geometries differ or the file cannot be written.
FeatureTableStats writeFeatureTable(const std::filesystem::path& path, const HeightGrid& map,
                                    const CoefficientMaps& k,
                                    const DescriptorBlock* descriptors = nullptr);

}  // namespace foothold
