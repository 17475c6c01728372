#include "foothold/mapping/height_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

CoefficientSmoothing parseCoefficientSmoothing(std::string_view text) {
  if (text == "none") return CoefficientSmoothing::kNone;
  if (text == "binomial3") return CoefficientSmoothing::kBinomial3;
  throw InputError("unknown snapshot smoothing '" + std::string(text) +
                   "' (expected none or binomial3)");
}

std::string_view coefficientSmoothingName(CoefficientSmoothing smoothing) noexcept {
  return smoothing == CoefficientSmoothing::kNone ? "none" : "binomial3";
}

void smoothHeightsBinomial3(const HeightGrid& raw, HeightGrid& out, CellBlock block) {
  if (!raw.geometry().sameAs(out.geometry())) {
    throw InputError("height smoothing: the output grid's geometry differs from the input's");
  }
  const int rows = raw.rows();
  const int cols = raw.cols();
  block.first_row = std::max(block.first_row, 0);
  block.first_col = std::max(block.first_col, 0);
  block.last_row = std::min(block.last_row, rows - 1);
  block.last_col = std::min(block.last_col, cols - 1);
  for (int i = block.first_row; i <= block.last_row; ++i) {
    for (int j = block.first_col; j <= block.last_col; ++j) {
      const bool interior = i > 0 && j > 0 && i + 1 < rows && j + 1 < cols;
      double sum = 0.0;
      bool all_known = interior;
      // Row sums of (1 2 1), then (1 2 1) across the rows: 16 in all.
      for (int di = -1; di <= 1 && all_known; ++di) {
        const double left = raw(i + di, j - 1);
        const double centre = raw(i + di, j);
        const double right = raw(i + di, j + 1);
        const double row = left + 2.0 * centre + right;
        all_known = !std::isnan(row);
        sum += (di == 0 ? 2.0 : 1.0) * row;
      }
      out(i, j) = all_known ? sum / 16.0 : raw(i, j);
    }
  }
}

}  // namespace foothold
