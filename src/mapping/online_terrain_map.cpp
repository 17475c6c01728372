#include "foothold/mapping/online_terrain_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"

namespace foothold {

OnlineTerrainMap::OnlineTerrainMap(const ElevationMapParams& params, const GridGeometry& area,
                                   const Eigen::Vector2d& centre)
    : map_(params, centre, area.origin), snapshot_(area) {
  if (area.rows <= 0 || area.cols <= 0) {
    throw InputError("online terrain map: the area must have at least one cell");
  }
  if (smoothing()) smoothed_ = HeightGrid(area, std::numeric_limits<double>::quiet_NaN());
}

CellBlock OnlineTerrainMap::cellsOf(const Eigen::AlignedBox2d& region, int margin) const {
  const GridGeometry& g = area();
  auto index = [&g](double value, double origin, bool up) {
    const double t = (value - origin) / g.resolution;
    const double bound = up ? std::ceil(t) : std::floor(t);
    return static_cast<int>(
        std::clamp(bound, -2.0, static_cast<double>(std::max(g.rows, g.cols)) + 2.0));
  };
  CellBlock block;
  block.first_col = index(region.min().x(), g.origin.x(), false) - margin;
  block.last_col = index(region.max().x(), g.origin.x(), true) + margin;
  block.first_row = index(region.min().y(), g.origin.y(), false) - margin;
  block.last_row = index(region.max().y(), g.origin.y(), true) + margin;
  return block;
}

void OnlineTerrainMap::markChanged(const Eigen::AlignedBox2d& box) {
  // The spatial pass of a scan reaches neighbourhood_radius cells beyond the
  // cells it touched; one cell of slack on each side covers a snapshot cell
  // whose centre falls just outside a changed map cell.
  const double grow =
      (map_.params().neighbourhood_radius + 1) * map_.params().resolution + area().resolution;
  pending_.extend(box.min() - Eigen::Vector2d::Constant(grow));
  pending_.extend(box.max() + Eigen::Vector2d::Constant(grow));
}

IntegrationStats OnlineTerrainMap::integrateFrame(std::span<const Eigen::Vector3d> points,
                                                  const Eigen::Vector3d& camera_position,
                                                  const Eigen::Vector2d& robot_xy) {
  map_.moveTo(robot_xy);
  const IntegrationStats stats = map_.integrate(points, camera_position);
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& p : points) {
    if (p.allFinite()) box.extend(p.head<2>());
  }
  if (!box.isEmpty()) markChanged(box);
  return stats;
}

int OnlineTerrainMap::integrateFootContact(const Eigen::Vector3d& contact_point,
                                           double footprint_radius) {
  const int written = map_.integrateContact(contact_point, footprint_radius);
  if (written > 0) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(footprint_radius);
    markChanged(Eigen::AlignedBox2d(contact_point.head<2>() - r, contact_point.head<2>() + r));
  }
  return written;
}

void OnlineTerrainMap::refresh() {
  if (pending_.isEmpty()) return;
  map_.mergeKnownInto(snapshot_, pending_);
  // A changed cell also changes the smoothed height of its neighbours.
  if (smoothing()) smoothHeightsBinomial3(snapshot_.height, smoothed_, cellsOf(pending_, 1));
  pending_.setEmpty();
}

}  // namespace foothold
