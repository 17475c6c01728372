// The per-cell assessment of one search as a CSV file (Fig. 6, `foothold score`).
//
// Columns: i,j,x,y,K1,K2,K3,K4,Q,excluded,z,chosen — one row per window cell
// in row-major order; i, j are the map row and column (cells off the map
// keep their would-be indices and NaN values), x, y the cell centre [m],
// K1, K2, K4 and z in metres, K3 in radians, excluded the ExclusionReason
// name ("none" if acceptable), chosen 1 for the chosen cell.
#pragma once

#include <filesystem>

#include "foothold/selection/foothold_planner.hpp"

namespace foothold {

/// Writes the table of `workspace` (filled by a planner for a map of
/// geometry `geometry`) atomically.
void writeScoreTable(const std::filesystem::path& path, const GridGeometry& geometry,
                     const SelectionWorkspace& workspace, const FootholdChoice& choice);

}  // namespace foothold
