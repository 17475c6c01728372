// Certainty layers to and from plain numbers: a CSV or PNG map file, a numpy
// array, a replay recording. An elevation map keeps its certainty as CAS
// counts (CertaintyGrid, grid.hpp); a count read from elsewhere arrives as a
// double and must be a whole number the map could have counted.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Sets every cell of `counts` from `values` (row-major, one per cell). NaN is
/// unknown (0). InputError naming `source`, the cell and the value for any
/// other value that is not a whole number in [0, 255], and when the sizes
/// differ. Does not allocate.
void assignCertainty(std::span<const double> values, CertaintyGrid& counts,
                     const std::string& source);

/// The counts of `values` as a CertaintyGrid of the same geometry
/// (assignCertainty).
[[nodiscard]] CertaintyGrid certaintyFromValues(const Grid<double>& values,
                                                const std::string& source);

/// Reads a certainty grid file (CSV or PNG, as `foothold scan` writes
/// NAME.certainty.csv) on the cells of `map`, whatever its sidecar says.
/// InputError starting with `label` when its cell counts differ from the
/// map's or a cell holds anything but a count (assignCertainty).
[[nodiscard]] CertaintyGrid loadCertaintyGrid(const std::filesystem::path& path,
                                              const GridGeometry& map, const std::string& label);

/// The counts as doubles, for files and arrays of heights' type.
[[nodiscard]] Grid<double> certaintyAsValues(const CertaintyGrid& counts);

}  // namespace foothold
