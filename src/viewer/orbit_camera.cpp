#include "foothold/viewer/orbit_camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace foothold {
namespace {

constexpr double kOrbitRadPerPx = 0.008;
constexpr double kMaxPitch = 1.55;  // just short of straight down [rad]
constexpr double kZoomPerStep = 0.9;

}  // namespace

Eigen::Vector3d OrbitCamera::eye() const noexcept {
  const double c = std::cos(pitch);
  return target + distance * Eigen::Vector3d(c * std::cos(yaw), c * std::sin(yaw), std::sin(pitch));
}

Eigen::Matrix4f OrbitCamera::viewProjection(double aspect) const noexcept {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.row(0).head<3>() = s;
  view.row(1).head<3>() = u;
  view.row(2).head<3>() = -f;
  view(0, 3) = -s.dot(e);
  view(1, 3) = -u.dot(e);
  view(2, 3) = f.dot(e);
  // Near and far planes scale with the distance so close-ups and overviews
  // both keep depth precision.
  const double near_plane = std::max(1e-3, distance * 0.02);
  const double far_plane = distance * 50.0 + 10.0;
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = t / std::max(aspect, 1e-6);
  proj(1, 1) = t;
  proj(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
  proj(2, 3) = -2.0 * far_plane * near_plane / (far_plane - near_plane);
  proj(3, 2) = -1.0;
  return (proj * view).cast<float>();
}

void OrbitCamera::orbit(double dx_px, double dy_px) noexcept {
  yaw -= dx_px * kOrbitRadPerPx;
  pitch = std::clamp(pitch + dy_px * kOrbitRadPerPx, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx_px, double dy_px, double viewport_height_px) noexcept {
  const Eigen::Vector3d f = (target - eye()).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  // Metres per pixel at the target's depth.
  const double scale = 2.0 * distance * std::tan(0.5 * fov_y) / std::max(viewport_height_px, 1.0);
  target += (-dx_px * s + dy_px * u) * scale;
}

void OrbitCamera::zoom(double steps) noexcept {
  distance = std::clamp(distance * std::pow(kZoomPerStep, steps), 0.05, 50.0);
}

}  // namespace foothold
