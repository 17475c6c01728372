// Range-dependent measurement noise of a triangulating range sensor.
//
// A structured-light sensor finds a point as the intersection of the camera
// ray through the detected stripe pixel with the laser plane. A pixel error
// moves that intersection along the laser ray by an amount that grows with
// the square of the range (depth error of triangulation ∝ r² / (f·b)), on top
// of a constant part (stripe-centre detection, calibration). The sensor uses
// this model to perturb its points; the elevation map uses the same model to
// size its consistency gate, so the two cannot disagree about the noise.
#pragma once

namespace foothold {

/// Standard deviation of the range error: σ(r) = sigma_base + sigma_per_range_squared · r².
struct RangeNoiseModel {
  double sigma_base = 0.0005;              ///< constant part [m]
  double sigma_per_range_squared = 0.015;  ///< growth with range [1/m] (σ in m, r in m)

  /// Noise standard deviation [m] at range `range` [m] from the camera.
  [[nodiscard]] double sigma(double range) const noexcept {
    return sigma_base + sigma_per_range_squared * range * range;
  }
  /// Same, from the squared range [m²] (saves a square root in hot loops).
  [[nodiscard]] double sigmaFromSquaredRange(double range_squared) const noexcept {
    return sigma_base + sigma_per_range_squared * range_squared;
  }
  /// Throws InputError unless both coefficients are finite and ≥ 0.
  void validate() const;
};

}  // namespace foothold
