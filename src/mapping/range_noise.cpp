#include "foothold/mapping/range_noise.hpp"

#include <cmath>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

void RangeNoiseModel::validate() const {
  if (!(std::isfinite(sigma_base) && sigma_base >= 0.0)) {
    throw InputError("noise.sigma_base must be a finite number >= 0 m, got " +
                     std::to_string(sigma_base));
  }
  if (!(std::isfinite(sigma_per_range_squared) && sigma_per_range_squared >= 0.0)) {
    throw InputError("noise.sigma_per_range_squared must be a finite number >= 0 1/m, got " +
                     std::to_string(sigma_per_range_squared));
  }
}

}  // namespace foothold
