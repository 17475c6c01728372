#include "foothold/control/foothold_pitch.hpp"

#include <cmath>

namespace foothold {

double footholdPitch(const std::array<Eigen::Vector3d, kLegCount>& footholds, double yaw) noexcept {
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : footholds)
    centre += p;
  centre /= static_cast<double>(kLegCount);
  double spread = 0.0, covariance = 0.0;
  for (const Eigen::Vector3d& p : footholds) {
    const double along = (p - centre).head<2>().dot(heading);
    spread += along * along;
    covariance += along * (p.z() - centre.z());
  }
  if (!(spread >= 1e-6)) return 0.0;  // also when a position is NaN
  const double pitch = -std::atan(covariance / spread);
  return std::isfinite(pitch) ? pitch : 0.0;  // a NaN height
}

}  // namespace foothold
