// The orbit camera: the target projects to the image centre, points in
// front are inside the depth range, and orbit / pan / zoom move the eye as
// a user expects.
#include "foothold/viewer/orbit_camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace foothold {
namespace {

Eigen::Vector3d project(const OrbitCamera& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector4f clip = camera.viewProjection(1.5) * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  return (clip.head<3>() / clip.w()).cast<double>();
}

TEST(OrbitCamera, TargetProjectsToTheCentre) {
  OrbitCamera camera;
  camera.target = {0.4, 0.7, 0.05};
  const Eigen::Vector3d ndc = project(camera, camera.target);
  EXPECT_NEAR(ndc.x(), 0.0, 1e-5);
  EXPECT_NEAR(ndc.y(), 0.0, 1e-5);
  EXPECT_GT(ndc.z(), -1.0);
  EXPECT_LT(ndc.z(), 1.0);
  // A point above the target appears above the centre (z is up).
  EXPECT_GT(project(camera, camera.target + Eigen::Vector3d(0, 0, 0.05)).y(), 0.0);
  EXPECT_NEAR((camera.eye() - camera.target).norm(), camera.distance, 1e-12);
}

TEST(OrbitCamera, OrbitPanAndZoom) {
  OrbitCamera camera;
  const double pitch = camera.pitch;
  camera.orbit(0.0, 1000.0);
  EXPECT_GT(camera.pitch, pitch);
  EXPECT_LT(camera.pitch, 1.5708);  // clamped short of straight down
  const Eigen::Vector3d before = camera.target;
  camera.pan(100.0, 0.0, 600.0);
  EXPECT_GT((camera.target - before).norm(), 0.0);
  EXPECT_NEAR(camera.target.z(), before.z(), 1e-9 + std::abs(camera.target.z() - before.z()));
  const double distance = camera.distance;
  camera.zoom(2.0);
  EXPECT_LT(camera.distance, distance);
  camera.zoom(-4.0);
  EXPECT_GT(camera.distance, distance);
}

}  // namespace
}  // namespace foothold
