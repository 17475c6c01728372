#include "foothold/control/foothold_pitch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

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

double groundPitch(double behind, double ahead) noexcept {
  return -std::atan((ahead - behind) / (2.0 * kGroundPitchHalfSpan));  // NaN stays NaN
}

double stepPitch(const std::array<Eigen::Vector3d, kLegCount>& footholds,
                 const std::array<double, kLegCount>& ground_pitches, double yaw) noexcept {
  // The median, not the mean: a foot near a riser sees the riser within
  // its span, and one such foot must not cancel a flight's pitch.
  std::array<double, kLegCount> known{};
  std::size_t n = 0;
  for (const double p : ground_pitches) {
    if (!std::isfinite(p)) continue;
    std::size_t k = n++;  // insertion in order (six values at most)
    for (; k > 0 && known[k - 1] > p; --k)
      known[k] = known[k - 1];
    known[k] = p;
  }
  const double ground =
      n == 0 ? 0.0 : (n % 2 == 1 ? known[n / 2] : 0.5 * (known[n / 2 - 1] + known[n / 2]));
  return footholdPitch(footholds, yaw) - ground;
}

double softDeadBand(double pitch, double band) noexcept {
  return pitch - std::clamp(pitch, -band, band);
}

}  // namespace foothold
