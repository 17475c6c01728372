#include "foothold/terrain/ground_primitive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// Points this close to a step edge or pit rim count as beyond / inside it, so
// that cells exactly on the line (the grid-aligned default cases) do not flip
// with the last bit of a cosine.
constexpr double kEdgeTolerance = 1e-9;  // [m]

// The profile of one validated spec, with its rotation precomputed so the
// per-cell loops only do arithmetic.
class ProfileEvaluator {
 public:
  explicit ProfileEvaluator(const PrimitiveSpec& spec)
      : kind_(spec.kind),
        height_(spec.height),
        size_(spec.effectiveSize()),
        centre_(spec.centre),
        cos_yaw_(std::cos(spec.yaw)),
        sin_yaw_(std::sin(spec.yaw)),
        hole_radius2_((size_ + kEdgeTolerance) * (size_ + kEdgeTolerance)) {}

  [[nodiscard]] double operator()(double x, double y) const noexcept {
    const double dx = x - centre_.x();
    const double dy = y - centre_.y();
    const double u = cos_yaw_ * dx + sin_yaw_ * dy;
    switch (kind_) {
      case PrimitiveKind::kFlat:
        return 0.0;
      case PrimitiveKind::kSlope:
        return height_ * std::clamp(u / size_ + 0.5, 0.0, 1.0);
      case PrimitiveKind::kStepEdge:
        return u >= size_ - kEdgeTolerance ? 0.0 : height_;
      case PrimitiveKind::kStepBase:
        return u >= size_ - kEdgeTolerance ? height_ : 0.0;
      case PrimitiveKind::kHole:
        return dx * dx + dy * dy <= hole_radius2_ ? -height_ : 0.0;
      case PrimitiveKind::kHill: {
        const double r = std::sqrt(dx * dx + dy * dy);
        return r < size_ ? 0.5 * height_ * (1.0 + std::cos(std::numbers::pi * r / size_)) : 0.0;
      }
      case PrimitiveKind::kRidge:
        return height_ * std::max(0.0, 1.0 - 2.0 * std::abs(u) / size_);
    }
    return 0.0;
  }

 private:
  PrimitiveKind kind_;
  double height_;
  double size_;
  Eigen::Vector2d centre_;
  double cos_yaw_;
  double sin_yaw_;
  double hole_radius2_;  // squared pit radius with the rim tolerance [m²]
};

// Inclusive index range [first, last] of the cells whose centre coordinate
// lies in [low, high]; empty (first > last) when none does. Works in double
// until the clamp so an infinite radius cannot overflow an int.
struct IndexRange {
  int first;
  int last;
};
IndexRange cellsCovering(double low, double high, double origin, double resolution, int count) {
  const double first = std::ceil((low - origin) / resolution - 1e-9);
  const double last = std::floor((high - origin) / resolution + 1e-9);
  const double max_index = static_cast<double>(count - 1);
  if (first > max_index || last < 0.0) return {1, 0};
  return {static_cast<int>(std::max(first, 0.0)), static_cast<int>(std::min(last, max_index))};
}

}  // namespace

std::string_view toString(PrimitiveKind kind) noexcept {
  return toString(toTerrainKind(kind));
}

TerrainKind toTerrainKind(PrimitiveKind kind) noexcept {
  switch (kind) {
    case PrimitiveKind::kFlat:
      return TerrainKind::kFlat;
    case PrimitiveKind::kSlope:
      return TerrainKind::kSlope;
    case PrimitiveKind::kStepEdge:
      return TerrainKind::kStepEdge;
    case PrimitiveKind::kStepBase:
      return TerrainKind::kStepBase;
    case PrimitiveKind::kHole:
      return TerrainKind::kHole;
    case PrimitiveKind::kHill:
      return TerrainKind::kHill;
    case PrimitiveKind::kRidge:
      return TerrainKind::kRidge;
  }
  return TerrainKind::kFlat;
}

std::optional<PrimitiveKind> toPrimitiveKind(TerrainKind kind) noexcept {
  for (PrimitiveKind primitive : kGroundPrimitives) {
    if (toTerrainKind(primitive) == kind) return primitive;
  }
  return std::nullopt;
}

double defaultPrimitiveSize(PrimitiveKind kind) noexcept {
  switch (kind) {
    case PrimitiveKind::kFlat:
      return 0.0;
    case PrimitiveKind::kSlope:
      return 0.08;  // the ramp spans the whole 7.5 cm window
    case PrimitiveKind::kStepEdge:
    case PrimitiveKind::kStepBase:
      return 0.01;  // one foot radius: a foot at the centre has its rim at the edge
    case PrimitiveKind::kHole:
      return 0.02;  // twice the foot radius: the foot fits in
    case PrimitiveKind::kHill:
      return 0.04;  // the bump fills the window
    case PrimitiveKind::kRidge:
      return 0.06;  // flanks of 3 cm each side of the crest
  }
  return 0.0;
}

double PrimitiveSpec::effectiveSize() const noexcept {
  return size.has_value() ? *size : defaultPrimitiveSize(kind);
}

void PrimitiveSpec::validate() const {
  const std::string name(toString(kind));
  if (!std::isfinite(height) || height < 0.0 || height > kMaxPrimitiveHeight) {
    throw InputError(name + " primitive: height must be in [0, " +
                     formatNumber(kMaxPrimitiveHeight) + "] m, got " + formatNumber(height));
  }
  if (!std::isfinite(yaw)) throw InputError(name + " primitive: yaw must be finite");
  if (!centre.allFinite()) throw InputError(name + " primitive: centre must be finite");
  if (size.has_value() && (!std::isfinite(*size) || *size <= 0.0)) {
    throw InputError(name + " primitive: size must be a positive number of metres, got " +
                     formatNumber(*size));
  }
  if (std::isnan(footprint_radius) || footprint_radius <= 0.0) {
    throw InputError(name + " primitive: footprint radius must be positive, got " +
                     formatNumber(footprint_radius));
  }
  if (!std::isfinite(base_height))
    throw InputError(name + " primitive: base height must be finite");
}

double primitiveProfile(const PrimitiveSpec& spec, const Eigen::Vector2d& xy) noexcept {
  return ProfileEvaluator(spec)(xy.x(), xy.y());
}

HeightGrid generatePrimitiveTerrain(const GridGeometry& geometry, const PrimitiveSpec& spec) {
  spec.validate();
  HeightGrid grid(geometry, 0.0);
  const ProfileEvaluator profile(spec);
  for (int i = 0; i < grid.rows(); ++i) {
    const double y = geometry.origin.y() + i * geometry.resolution;
    for (int j = 0; j < grid.cols(); ++j) {
      grid(i, j) = spec.base_height + profile(geometry.origin.x() + j * geometry.resolution, y);
    }
  }
  return grid;
}

void stampPrimitive(HeightGrid& grid, const PrimitiveSpec& spec) {
  spec.validate();
  if (grid.empty()) return;
  const GridGeometry& g = grid.geometry();
  const double radius = spec.footprint_radius;
  const IndexRange rows = cellsCovering(spec.centre.y() - radius, spec.centre.y() + radius,
                                        g.origin.y(), g.resolution, g.rows);
  const IndexRange cols = cellsCovering(spec.centre.x() - radius, spec.centre.x() + radius,
                                        g.origin.x(), g.resolution, g.cols);
  const double radius2 = radius * radius;  // +inf stays +inf
  const ProfileEvaluator profile(spec);
  for (int i = rows.first; i <= rows.last; ++i) {
    const double y = g.origin.y() + i * g.resolution;
    const double dy = y - spec.centre.y();
    for (int j = cols.first; j <= cols.last; ++j) {
      const double x = g.origin.x() + j * g.resolution;
      const double dx = x - spec.centre.x();
      if (dx * dx + dy * dy > radius2) continue;
      const double p = profile(x, y);
      grid(i, j) = spec.mode == StampMode::kAdd ? grid(i, j) + p : spec.base_height + p;
    }
  }
}

}  // namespace foothold
