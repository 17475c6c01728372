// The viewer's camera: it orbits a target point (yaw about z, pitch above
// the horizon, distance), pans by moving the target and, in follow mode,
// keeps the target on the robot's trunk. It only computes matrices; the
// window or the off-screen renderer feeds it mouse input or a fixed view.
#pragma once

#include <Eigen/Core>

namespace foothold {

struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< point looked at [m]
  double distance = 0.6;                             ///< eye to target [m], > 0
  double yaw = -2.2;    ///< azimuth of the eye around the target, from +x [rad]
  double pitch = 0.55;  ///< elevation of the eye above the target's horizon [rad]
  double fov_y = 0.8;   ///< vertical field of view [rad]

  /// Eye position [m].
  [[nodiscard]] Eigen::Vector3d eye() const noexcept;
  /// World → clip matrix for an image of aspect ratio width / height.
  [[nodiscard]] Eigen::Matrix4f viewProjection(double aspect) const noexcept;

  /// Mouse drag by (dx, dy) pixels: orbit.
  void orbit(double dx_px, double dy_px) noexcept;
  /// Mouse drag: move the target in the view plane (a drag follows the cursor).
  void pan(double dx_px, double dy_px, double viewport_height_px) noexcept;
  /// Scroll: wheel steps, positive zooms in.
  void zoom(double steps) noexcept;
};

}  // namespace foothold
