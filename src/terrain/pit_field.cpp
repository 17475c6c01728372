#include "foothold/terrain/pit_field.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "cell_shapes.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform;

constexpr int kPlacementAttempts = 10000;

void requireInRange(double value, double low_open, double high, const char* what) {
  if (!std::isfinite(value) || value <= low_open || value > high) {
    throw InputError(std::string("pit field: ") + what + " must be in (" + formatNumber(low_open) +
                     ", " + formatNumber(high) + "], got " + formatNumber(value));
  }
}

// Pits binned on a square lattice of side ≥ the largest pit diameter plus
// min_wall, so a new pit need only be checked against the 3 × 3 bins around
// it.
class PitBins {
 public:
  PitBins(const Eigen::Vector2d& origin, double side) : origin_(origin), side_(side) {}

  [[nodiscard]] bool isFree(const Pit& pit, double min_wall, const std::vector<Pit>& pits) const {
    const auto [bx, by] = binOf(pit.centre);
    for (long long dy = -1; dy <= 1; ++dy) {
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto found = bins_.find(key(bx + dx, by + dy));
        if (found == bins_.end()) continue;
        for (std::size_t k : found->second) {
          const Pit& other = pits[k];
          if ((other.centre - pit.centre).norm() < other.radius + pit.radius + min_wall)
            return false;
        }
      }
    }
    return true;
  }
  void add(const Pit& pit, std::size_t index) {
    const auto [bx, by] = binOf(pit.centre);
    bins_[key(bx, by)].push_back(index);
  }

 private:
  [[nodiscard]] std::pair<long long, long long> binOf(const Eigen::Vector2d& p) const {
    return {static_cast<long long>(std::floor((p.x() - origin_.x()) / side_)),
            static_cast<long long>(std::floor((p.y() - origin_.y()) / side_))};
  }
  static long long key(long long bx, long long by) { return bx * 1000003LL + by; }

  Eigen::Vector2d origin_;
  double side_;
  std::unordered_map<long long, std::vector<std::size_t>> bins_;
};

}  // namespace

void PitFieldParams::validate() const {
  requireInRange(diameter_min, 0.0, 1.0, "diameter min [m]");
  requireInRange(diameter_max, 0.0, 1.0, "diameter max [m]");
  if (diameter_max < diameter_min) {
    throw InputError("pit field: diameter max " + formatNumber(diameter_max) +
                     " m is below diameter min " + formatNumber(diameter_min) + " m");
  }
  requireInRange(depth, 0.0, 1.0, "depth [m]");
  requireInRange(coverage, 0.0, 0.4, "coverage");
  if (!std::isfinite(min_wall) || min_wall < 0.0 || min_wall > 1.0) {
    throw InputError("pit field: min wall must be in [0, 1] m, got " + formatNumber(min_wall));
  }
}

PitField generatePitField(const GridGeometry& geometry, const PitFieldParams& params,
                          std::uint64_t seed) {
  params.validate();
  geometry.validate();
  PitField field;
  field.heights = HeightGrid(geometry, 0.0);
  const cell_shapes::ScatterArea area = cell_shapes::scatterArea(geometry, 0.0, params.coverage);
  const Eigen::Vector2d& low = area.low;
  const Eigen::Vector2d& high = area.high;
  const std::size_t target = area.target_cells;

  std::mt19937_64 rng(seed);
  PitBins bins(low, params.diameter_max + params.min_wall);
  std::size_t covered = 0;
  while (covered < target) {
    Pit pit;
    pit.radius = 0.5 * uniform(rng, params.diameter_min, params.diameter_max);
    bool placed = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !placed; ++attempt) {
      pit.centre = {uniform(rng, low.x(), high.x()), uniform(rng, low.y(), high.y())};
      placed = bins.isFree(pit, params.min_wall, field.pits);
    }
    if (!placed) {
      throw InputError("pit field: no free place for pit " + std::to_string(field.pits.size()) +
                       " in " + std::to_string(kPlacementAttempts) + " tries: coverage " +
                       formatNumber(params.coverage) + " is too high for this grid and min wall " +
                       formatNumber(params.min_wall) + " m");
    }
    // Pits do not overlap, so every cell of this one is newly covered.
    cell_shapes::forEachCellInEllipse(geometry, pit.centre, pit.radius, pit.radius, 0.0,
                                      [&](int i, int j, double) {
                                        field.heights(i, j) = -params.depth;
                                        ++covered;
                                      });
    bins.add(pit, field.pits.size());
    field.pits.push_back(pit);
  }
  return field;
}

}  // namespace foothold
