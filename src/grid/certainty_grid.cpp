#include "foothold/grid/certainty_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/map_io.hpp"

namespace foothold {

void assignCertainty(std::span<const double> values, CertaintyGrid& counts,
                     const std::string& source) {
  if (values.size() != counts.values().size()) {
    throw InputError(source + ": " + std::to_string(values.size()) + " certainty values for " +
                     std::to_string(counts.values().size()) + " cells");
  }
  const int cols = counts.cols();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) {
      counts.values()[i] = 0;
      continue;
    }
    if (!(v >= 0.0 && v <= 255.0) || v != std::floor(v)) {
      const auto cell = static_cast<int>(i);
      throw InputError(source + ": certainty at row " + std::to_string(cell / cols) + ", col " +
                       std::to_string(cell % cols) +
                       " must be a whole number in [0, 255] (a CAS count), got " + formatNumber(v));
    }
    counts.values()[i] = static_cast<std::uint8_t>(v);
  }
}

CertaintyGrid certaintyFromValues(const Grid<double>& values, const std::string& source) {
  CertaintyGrid counts(values.geometry(), 0);
  assignCertainty(values.values(), counts, source);
  return counts;
}

CertaintyGrid loadCertaintyGrid(const std::filesystem::path& path, const GridGeometry& map,
                                const std::string& label) {
  MapLoadOptions same;
  same.resolution = map.resolution;
  same.origin = map.origin;
  const Grid<double> values = loadHeightGrid(path, same);
  if (!values.geometry().sameAs(map)) {
    throw InputError(label + ": " + path.string() + " has " + std::to_string(values.rows()) +
                     " x " + std::to_string(values.cols()) + " cells, the map " +
                     std::to_string(map.rows) + " x " + std::to_string(map.cols));
  }
  return certaintyFromValues(values, label + " " + path.string());
}

Grid<double> certaintyAsValues(const CertaintyGrid& counts) {
  Grid<double> values(counts.geometry(), 0.0);
  std::copy(counts.values().begin(), counts.values().end(), values.values().begin());
  return values;
}

}  // namespace foothold
