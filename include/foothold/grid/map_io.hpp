// Height-map files: CSV and 16-bit PNG, each with an optional YAML sidecar.
//
// CSV: one grid row per line, comma-separated heights in metres, `nan` for
// unknown; line i is row i; no header. The sidecar NAME.yaml beside NAME.csv
// holds `resolution` (m) and `origin: [x, y]` (m).
// PNG: 16-bit grayscale; the sidecar (required) holds resolution, origin,
// min_height and max_height (m). Pixel 0 is unknown, pixels 1..65535 map
// linearly onto [min_height, max_height]; image row i is grid row i.
// Explicit options override the sidecar, which overrides the defaults
// (resolution 0.005 m, origin 0, 0). Every malformed file raises InputError
// with the file name and what is wrong.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Geometry overrides for loading; unset fields come from the sidecar or the defaults.
struct MapLoadOptions {
  std::optional<double> resolution;       ///< cell side [m]
  std::optional<Eigen::Vector2d> origin;  ///< centre of cell (0, 0) [m]
};

/// Loads a .csv or .png height map (by extension).
[[nodiscard]] HeightGrid loadHeightGrid(const std::filesystem::path& path,
                                        const MapLoadOptions& options = {});

/// Writes a .csv or .png height map (by extension) and its YAML sidecar, atomically.
void saveHeightGrid(const HeightGrid& grid, const std::filesystem::path& path);

/// Path of the YAML sidecar of a map file: NAME.csv → NAME.yaml.
[[nodiscard]] std::filesystem::path sidecarPath(const std::filesystem::path& map_path);

}  // namespace foothold
