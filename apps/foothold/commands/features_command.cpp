// `foothold features`: the terrain coefficients K1..K4 of every cell of a
// height map for one foot motion and nominal foothold, as a CSV table, plus a
// short summary on stdout; with --descriptors also the terrain descriptors.
// See docs/features.md.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/features/feature_table.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/grid/map_io.hpp"

namespace foothold::cli {
namespace {

struct FeaturesOptions {
  std::string map;
  double resolution = 0.0;
  std::string origin;
  std::string foot_dir;
  std::string nominal;
  std::string out;
  bool descriptors = false;
  std::string certainty;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* origin_option = nullptr;
};

/// "min …, max …" of a column, or "none defined".
std::string rangeText(const ValueRange& r, int decimals) {
  if (r.defined == 0) return "none defined";
  return fmt::format("min {:.{}f}, max {:.{}f}", r.low, decimals, r.high, decimals);
}

void runFeatures(const FeaturesOptions& o) {
  MapLoadOptions load;
  if (o.resolution_option->count() > 0) {
    if (!std::isfinite(o.resolution) || o.resolution <= 0.0) {
      throw InputError("--resolution: must be a positive number of metres, got " +
                       fmt::format("{}", o.resolution));
    }
    load.resolution = o.resolution;
  }
  if (o.origin_option->count() > 0) load.origin = parseVector2(o.origin, "--origin");
  const Eigen::Vector3d foot_direction = parseVector3(o.foot_dir, "--foot-dir");
  if (foot_direction.isZero(0.0)) {
    throw InputError("--foot-dir: the foot motion must be a non-zero vector, got '" + o.foot_dir +
                     "'");
  }
  const Eigen::Vector2d nominal = parseVector2(o.nominal, "--nominal");

  if (!o.certainty.empty() && !o.descriptors) {
    throw InputError("--certainty: only used with --descriptors");
  }
  const HeightGrid map = loadHeightGrid(o.map, load);
  CoefficientMaps k;
  computeMapCoefficients(map, foot_direction, nominal, k);

  CertaintyGrid certainty;
  if (!o.certainty.empty())
    certainty = loadCertaintyGrid(o.certainty, map.geometry(), "--certainty");
  DescriptorBlock descriptors;
  if (o.descriptors) {
    DescriptorWorkspace workspace;
    computeDescriptorMap(map, o.certainty.empty() ? nullptr : &certainty, {}, workspace,
                         descriptors);
  }

  const FeatureTableStats stats =
      writeFeatureTable(o.out, map, k, o.descriptors ? &descriptors : nullptr);
  const GridGeometry& g = map.geometry();
  const auto& ranges = stats.coefficients;
  std::cout << fmt::format(
      "features: {} x {} cells (rows x cols, {} in all), {} with K1..K4 all defined\n"
      "  foot direction ({}, {}, {}), nominal foothold ({}, {}) m\n"
      "  K1 [m]:   {}\n"
      "  K2 [m]:   {}\n"
      "  K3 [rad]: {}\n"
      "  K4 [m]:   {}\n"
      "-> {}\n",
      g.rows, g.cols, g.cellCount(), stats.all_defined, foot_direction.x(), foot_direction.y(),
      foot_direction.z(), nominal.x(), nominal.y(), rangeText(ranges[0], 6),
      rangeText(ranges[1], 6), rangeText(ranges[2], 4), rangeText(ranges[3], 4), o.out);
}

}  // namespace

void addFeaturesCommand(CLI::App& app) {
  auto options = std::make_shared<FeaturesOptions>();
  CLI::App* sub = app.add_subcommand(
      "features",
      "Compute the terrain coefficients K1..K4 of every cell of a height map (Belter et al. "
      "2010, §IV-C) and write them as a CSV table i,j,x,y,z,K1,K2,K3,K4 (nan where "
      "undefined). "
      "See docs/features.md.");
  sub->add_option("--map", options->map, "Height map, .csv or .png (with YAML sidecar).")
      ->required()
      ->check(CLI::ExistingFile);
  options->resolution_option =
      sub->add_option("--resolution", options->resolution,
                      "Cell side [m]; overrides the sidecar (default: sidecar, else 0.005).");
  options->origin_option = sub->add_option(
      "--origin", options->origin,
      "Centre x,y of cell (0,0) [m]; overrides the sidecar (default: sidecar, else 0,0).");
  sub->add_option("--foot-dir", options->foot_dir,
                  "Foot motion at touch-down fx,fy,fz in the map frame (any non-zero length; "
                  "e.g. 0,0,-1 straight down). Required.")
      ->required();
  sub->add_option("--nominal", options->nominal,
                  "Nominal foothold x,y [m] for K4 (distance from each cell centre). Required.")
      ->required();
  sub->add_option("--out", options->out,
                  "Output CSV file, written atomically (header i,j,x,y,z,K1,K2,K3,K4; x, y, z, "
                  "K1, K2, K4 in m, K3 in rad).")
      ->required();
  sub->add_flag("--descriptors", options->descriptors,
                "Also write the terrain descriptors (k1_3x3, ..., certainty; docs/features.md "
                "\"Descriptors\") as further columns, with their default parameters.");
  sub->add_option("--certainty", options->certainty,
                  "Certainty grid (CSV/PNG of the map's shape) for the certainty descriptor "
                  "(default: none, certainty 0); only with --descriptors.");
  sub->callback([options] { runFeatures(*options); });
}

}  // namespace foothold::cli
