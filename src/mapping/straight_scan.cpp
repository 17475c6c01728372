#include "foothold/mapping/straight_scan.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/mapping/heightfield_raycaster.hpp"

namespace foothold {
namespace {

// A run longer than this many frames is a mistake (a speed in mm/s?), not a scan.
constexpr double kMaxFrames = 1e7;
constexpr double kDefaultEndMargin = 0.05;  // [m]

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("scan: " + what);
}

double medianHeight(const HeightGrid& terrain) {
  std::vector<double> known;
  known.reserve(terrain.values().size());
  for (double z : terrain.values()) {
    if (!std::isnan(z)) known.push_back(z);
  }
  require(!known.empty(), "the terrain has no known height");
  const auto middle = known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2);
  std::nth_element(known.begin(), middle, known.end());
  return *middle;
}

}  // namespace

void StraightScanOptions::validate() const {
  require(start.allFinite() && end.allFinite(), "start and end must be finite");
  require((end - start).norm() > 0.0, "start and end of the path must differ");
  // Beyond these bounds nothing is a walking robot's scan: a sensor a metre
  // up sees nothing within its range, and 10 m/s leaves a frame per metre.
  require(std::isfinite(trunk_height) && trunk_height > 0.0 && trunk_height <= 1.0,
          "trunk height must be in (0, 1] m, got " + std::to_string(trunk_height));
  require(std::isfinite(speed) && speed > 0.0 && speed <= 10.0,
          "speed must be in (0, 10] m/s, got " + std::to_string(speed));
  require(std::isfinite(artifact_tolerance) && artifact_tolerance > 0.0,
          "artifact tolerance must be a positive number of metres, got " +
              std::to_string(artifact_tolerance));
}

StraightScanOptions defaultStraightScan(const GridGeometry& terrain) {
  terrain.validate();
  const double x_first = terrain.origin.x();
  const double x_last = terrain.origin.x() + (terrain.cols - 1) * terrain.resolution;
  const double y_centre = terrain.origin.y() + 0.5 * (terrain.rows - 1) * terrain.resolution;
  const double margin = std::min(kDefaultEndMargin, 0.1 * (x_last - x_first));
  StraightScanOptions options;
  options.start = {x_first + margin, y_centre};
  options.end = {x_last - margin, y_centre};
  return options;
}

StraightScanResult runStraightScan(const HeightGrid& terrain, const StructuredLightSensor& sensor,
                                   ElevationMapParams map_params,
                                   const StraightScanOptions& options) {
  options.validate();
  require(!terrain.empty(), "the terrain is empty");
  const GridGeometry& geometry = terrain.geometry();
  const HeightfieldRaycaster caster(terrain);
  map_params.resolution = geometry.resolution;

  const Eigen::Vector2d path = options.end - options.start;
  const double length = path.norm();
  const Eigen::Vector2d heading = path / length;
  const double step = options.speed * sensor.framePeriod();
  const double frame_count = std::floor(length / step) + 1.0;
  require(frame_count <= kMaxFrames, "the path would take " + std::to_string(frame_count) +
                                         " frames; raise the speed or shorten the path");
  const auto frames = static_cast<std::size_t>(frame_count);
  const double trunk_z = medianHeight(terrain) + options.trunk_height;

  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  trunk.linear() = Eigen::AngleAxisd(std::atan2(heading.y(), heading.x()), Eigen::Vector3d::UnitZ())
                       .toRotationMatrix();

  StraightScanResult result;
  result.map = MapSnapshot(geometry);
  result.swept = Grid<std::uint8_t>(geometry, 0);
  Grid<std::uint8_t> artifact_cells(geometry, 0);
  StraightScanSummary& summary = result.summary;

  ElevationMap map(map_params, options.start, geometry.origin);
  std::mt19937_64 rng(options.seed);
  SensorFrame frame;
  for (std::size_t k = 0; k < frames; ++k) {
    const Eigen::Vector2d xy =
        options.start + std::min(static_cast<double>(k) * step, length) * heading;
    trunk.translation() = Eigen::Vector3d(xy.x(), xy.y(), trunk_z);
    sensor.scan(caster, trunk, rng, frame);
    map.moveTo(xy);
    map.integrate(frame.points, frame.camera_position);
    // Only cells within the neighbourhood radius of this frame's points can
    // have changed: merge that box rather than the whole window.
    Eigen::AlignedBox2d changed;
    for (const Eigen::Vector3d& p : frame.points)
      changed.extend(p.head<2>());
    if (!changed.isEmpty()) {
      const double grow = (map_params.neighbourhood_radius + 1) * map_params.resolution;
      changed.min().array() -= grow;
      changed.max().array() += grow;
      map.mergeKnownInto(result.map, changed);
    }

    // Evaluation bookkeeping, from what only a simulation knows.
    for (const Eigen::Vector3d& lit : frame.lit_points) {
      if (const auto cell = cellContaining(geometry, lit.head<2>())) result.swept(*cell) = 1;
    }
    for (std::size_t p = 0; p < frame.points.size(); ++p) {
      if (frame.is_artifact[p] == 0) continue;
      ++summary.artifacts_injected;
      const auto cell = cellContaining(geometry, frame.points[p].head<2>());
      if (!cell) continue;
      const double truth = terrain(*cell);
      if (!std::isnan(truth) &&
          std::abs(frame.points[p].z() - truth) > options.artifact_tolerance) {
        artifact_cells(*cell) = 1;
      }
    }
    summary.points += frame.points.size();
    summary.occluded += static_cast<std::size_t>(frame.occluded);
  }
  summary.frames = frames;
  summary.artifacts_corrected = static_cast<std::size_t>(map.totals().artifacts_corrected);

  const auto heights = result.map.height.values();
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const bool known = !std::isnan(heights[i]);
    if (artifact_cells.values()[i] != 0) {
      ++summary.artifact_cells;
      if (known && std::abs(heights[i] - terrain.values()[i]) > options.artifact_tolerance) {
        ++summary.artifacts_surviving;
        if (result.swept.values()[i] == 0) ++summary.artifacts_surviving_unswept;
      }
    }
    if (!known) continue;
    ++summary.known_cells;
    if (result.map.inferred.values()[i] != 0) ++summary.holes_filled;
  }
  for (std::uint8_t s : result.swept.values())
    summary.swept_cells += s;
  summary.errors = compareWithTruth(result.map.height, terrain);
  summary.known_fraction = knownFraction(result.map.height, result.swept);
  return result;
}

}  // namespace foothold
