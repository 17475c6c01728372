#include "foothold/mapping/heightfield_raycaster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// Below this horizontal speed a ray counts as vertical: the surface under it
// does not change along it, so one step spans the whole search.
constexpr double kVerticalRayThreshold = 1e-9;
// Regula falsi steps after the bracketing samples; the first is exact on a
// planar patch, the others only polish crossings over curved bilinear cells.
constexpr int kRefinementIterations = 4;

}  // namespace

HeightfieldRaycaster::HeightfieldRaycaster(const HeightGrid& terrain) : terrain_(&terrain) {
  if (terrain.empty()) throw InputError("ray casting needs a non-empty terrain grid");
  min_height_ = std::numeric_limits<double>::infinity();
  max_height_ = -std::numeric_limits<double>::infinity();
  for (double z : terrain.values()) {
    if (std::isnan(z)) continue;
    if (!std::isfinite(z)) throw InputError("terrain grid holds an infinite height");
    min_height_ = std::min(min_height_, z);
    max_height_ = std::max(max_height_, z);
  }
  if (min_height_ > max_height_) throw InputError("terrain grid has no known height");
  step_ = 0.5 * terrain.resolution();
}

double HeightfieldRaycaster::heightAt(const Eigen::Vector2d& xy) const noexcept {
  return interpolateHeight(*terrain_, xy);
}

std::optional<double> HeightfieldRaycaster::firstHit(const Eigen::Vector3d& origin,
                                                     const Eigen::Vector3d& direction,
                                                     double max_distance) const noexcept {
  if (!(max_distance > 0.0) || !origin.allFinite() || !direction.allFinite()) return std::nullopt;
  const double horizontal = std::hypot(direction.x(), direction.y());
  const double dt = horizontal > kVerticalRayThreshold ? step_ / horizontal : max_distance;

  // Only the part of the ray between the highest and the lowest terrain
  // height can cross the surface; start one step before it so that the first
  // sample is known to be above the surface.
  double t = 0.0;
  double t_end = max_distance;
  if (direction.z() < 0.0) {
    if (origin.z() > max_height_)
      t = std::max(0.0, (origin.z() - max_height_) / -direction.z() - dt);
    t_end = std::min(t_end, (origin.z() - min_height_) / -direction.z() + dt);
  } else if (origin.z() > max_height_) {
    return std::nullopt;
  }
  if (t > t_end) return std::nullopt;

  // Scalar arithmetic: this runs ~100 times per ray, and Eigen expressions
  // cost a lot in unoptimised (sanitizer) builds.
  const double ox = origin.x(), oy = origin.y(), oz = origin.z();
  const double dx = direction.x(), dy = direction.y(), dz = direction.z();
  auto clearance = [&](double s) {
    return oz + s * dz - heightAt(Eigen::Vector2d(ox + s * dx, oy + s * dy));
  };

  bool have_previous = false;
  double t_previous = 0.0;
  double f_previous = 0.0;
  for (;;) {
    const double ts = std::min(t, t_end);
    const double f = clearance(ts);
    if (std::isnan(f)) {
      have_previous = false;
    } else if (f <= 0.0) {
      // Entering known terrain already under its surface is not a visible hit.
      if (!have_previous) return std::nullopt;
      double a = t_previous, fa = f_previous, b = ts, fb = f;
      double root = a + (b - a) * fa / (fa - fb);
      for (int iteration = 0; iteration < kRefinementIterations; ++iteration) {
        const double fm = clearance(root);
        if (std::isnan(fm) || fm == 0.0) break;
        if (fm > 0.0) {
          a = root;
          fa = fm;
        } else {
          b = root;
          fb = fm;
        }
        root = a + (b - a) * fa / (fa - fb);
      }
      return root;
    } else {
      have_previous = true;
      t_previous = ts;
      f_previous = f;
    }
    if (ts >= t_end) return std::nullopt;
    t += dt;
  }
}

bool HeightfieldRaycaster::lineOfSight(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                       double end_margin, double tolerance) const noexcept {
  const double dx = to.x() - from.x(), dy = to.y() - from.y(), dz = to.z() - from.z();
  const double horizontal = std::hypot(dx, dy);
  // A height field has no overhangs: a vertical sight line is always clear.
  if (horizontal <= kVerticalRayThreshold) return true;
  const double s_end = 1.0 - end_margin / horizontal;
  if (s_end <= 0.0) return true;
  // Terrain can only block where the line is below the highest terrain.
  const double top = max_height_ + tolerance;
  double s = 0.0;
  if (from.z() > top) {
    if (dz >= 0.0) return true;
    s = (from.z() - top) / -dz;
  }
  const double ds = step_ / horizontal;
  for (;; s += ds) {
    const double sc = std::min(s, s_end);
    const double z = from.z() + sc * dz;
    const double h = heightAt(Eigen::Vector2d(from.x() + sc * dx, from.y() + sc * dy));
    if (h > z + tolerance) return false;  // false for NaN, as intended
    if (sc >= s_end) return true;
  }
}

}  // namespace foothold
