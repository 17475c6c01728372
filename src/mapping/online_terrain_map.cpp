#include "foothold/mapping/online_terrain_map.hpp"

#include <algorithm>
#include <cmath>

#include "foothold/core/error.hpp"

namespace foothold {

OnlineTerrainMap::OnlineTerrainMap(const ElevationMapParams& params, const GridGeometry& area,
                                   const Eigen::Vector2d& centre)
    : map_(params, centre, area.origin), snapshot_(area), certainty_(area, 0.0) {
  if (area.rows <= 0 || area.cols <= 0) {
    throw InputError("online terrain map: the area must have at least one cell");
  }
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
  // The certainty the selector reads, over the same cells.
  const GridGeometry& g = area();
  const auto first = [&](double lo, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((lo - origin) / g.resolution)), 0, count);
  };
  const auto last = [&](double hi, double origin, int count) {
    return std::clamp(static_cast<int>(std::ceil((hi - origin) / g.resolution)), -1, count - 1);
  };
  const int c0 = first(pending_.min().x(), g.origin.x(), g.cols);
  const int c1 = last(pending_.max().x(), g.origin.x(), g.cols);
  const int r0 = first(pending_.min().y(), g.origin.y(), g.rows);
  const int r1 = last(pending_.max().y(), g.origin.y(), g.rows);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c)
      certainty_(r, c) = snapshot_.certainty(r, c);
  }
  pending_.setEmpty();
}

}  // namespace foothold
