// Ray and line-of-sight queries against a height field.
//
// The simulated structured-light sensor needs two things from the true
// terrain: where a laser ray first meets the surface, and whether the camera
// can see that point. Both are answered here by marching along the ray over
// the bilinear surface through the cell centres (the surface interpolateHeight
// defines) in steps of half a cell, then refining a crossing by regula falsi.
// Heights are looked up without allocation, so a sensor frame of a few
// hundred rays costs a few hundred microseconds.
//
// Unknown (NaN) terrain heights and the area outside the grid are "no
// surface": a ray passes over them, never hits them, and they never block a
// line of sight. A ray that reaches known terrain already below its surface
// (it entered through the side of the data) reports no hit.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Read-only ray caster over a HeightGrid. Holds a reference: the grid must
/// outlive the caster and must not change while it is used.
class HeightfieldRaycaster {
 public:
  /// Precomputes the height range of `terrain`; throws InputError when the
  /// grid is empty or has no known height.
  explicit HeightfieldRaycaster(const HeightGrid& terrain);

  /// Distance t [m] along the unit direction `direction` from `origin` [m] to
  /// the first crossing of the surface, searched over t ∈ [0, max_distance];
  /// nullopt when the ray meets no known surface in that span.
  [[nodiscard]] std::optional<double> firstHit(const Eigen::Vector3d& origin,
                                               const Eigen::Vector3d& direction,
                                               double max_distance) const noexcept;

  /// True when the segment from `from` to `to` [m] stays above the surface
  /// (within `tolerance` [m]) except for its last `end_margin` metres of
  /// horizontal travel, where `to` itself lies on the surface.
  [[nodiscard]] bool lineOfSight(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 double end_margin, double tolerance) const noexcept;

  /// Surface height [m] at `xy` [m]; NaN where unknown or outside the grid.
  [[nodiscard]] double heightAt(const Eigen::Vector2d& xy) const noexcept;

  [[nodiscard]] const HeightGrid& terrain() const noexcept { return *terrain_; }
  [[nodiscard]] double minHeight() const noexcept { return min_height_; }  ///< [m]
  [[nodiscard]] double maxHeight() const noexcept { return max_height_; }  ///< [m]

 private:
  const HeightGrid* terrain_;
  double min_height_ = 0.0;
  double max_height_ = 0.0;
  double step_ = 0.0;  // horizontal march step [m]
};

}  // namespace foothold
