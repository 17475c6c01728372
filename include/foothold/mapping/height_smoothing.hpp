// Smoothing of a sensor map's heights before the terrain coefficients are
// computed from them.
//
// A range sensor leaves independent noise in every cell of its map, and the
// terrain coefficients amplify it: K1 = Σ (z_c − z_n) carries √72 ≈ 8.5 times
// a cell's noise, more than the K1 of the paper's rough ground itself
// (docs/mapping.md "Smoothing the heights of K1..K4"). The 3 × 3 binomial
// mean, weights (1 2 1) ⊗ (1 2 1) / 16, cuts uncorrelated noise to 0.375 of
// a cell's and keeps every plane exactly. A cell is smoothed only when all
// eight of its neighbours are known (a mean over fewer would bend a sloping
// plane at the map's border) and, for the same reason, an unknown cell stays
// unknown. The map's own estimates are never smoothed: the CAS filter keeps
// fusing raw measurements, and the smoothed copy serves K1..K4 only.
#pragma once

#include <string_view>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// What the heights K1..K4 are computed from get.
enum class CoefficientSmoothing {
  kNone,       ///< the map's heights as they are
  kBinomial3,  ///< the 3 × 3 binomial mean where all 8 neighbours are known
};

/// "none" / "binomial3" → CoefficientSmoothing; InputError naming the text otherwise.
[[nodiscard]] CoefficientSmoothing parseCoefficientSmoothing(std::string_view text);
/// CoefficientSmoothing → "none" / "binomial3".
[[nodiscard]] std::string_view coefficientSmoothingName(CoefficientSmoothing smoothing) noexcept;

/// Rows [first_row, last_row] and columns [first_col, last_col] of a grid, inclusive.
struct CellBlock {
  int first_row = 0, last_row = -1;
  int first_col = 0, last_col = -1;
};

/// Writes into `out` (same geometry as `raw`; InputError otherwise) the 3 × 3
/// binomial mean of `raw` at every cell of `block` whose eight neighbours are
/// all known, and raw's value at the other cells of the block. Cells outside
/// the block are not touched; the block is clipped to the grid.
void smoothHeightsBinomial3(const HeightGrid& raw, HeightGrid& out, CellBlock block);

}  // namespace foothold
