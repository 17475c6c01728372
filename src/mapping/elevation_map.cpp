#include "foothold/mapping/elevation_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Largest neighbourhood radius: 5 × 5 cells, 24 neighbours.
constexpr int kMaxNeighbourhoodRadius = 2;
constexpr int kMaxNeighbours =
    (2 * kMaxNeighbourhoodRadius + 1) * (2 * kMaxNeighbourhoodRadius + 1) - 1;
// The plain-mean mode counts measurements up to what a byte holds.
constexpr int kPlainMeanCountCap = 255;
// Lattice indices stay well inside 64-bit and double precision.
constexpr double kMaxLatticeIndex = 1e9;

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("elevation map: " + what);
}

std::int64_t floorMod(std::int64_t value, int modulus) noexcept {
  const std::int64_t r = value % modulus;
  return r < 0 ? r + modulus : r;
}

int cellsAlong(double length, double resolution) {
  return std::max(1, static_cast<int>(std::lround(length / resolution)));
}

}  // namespace

void ElevationMapParams::validate() const {
  require(size.allFinite() && size.x() > 0.0 && size.y() > 0.0,
          "size must be two positive lengths in metres, got [" + formatNumber(size.x()) + ", " +
              formatNumber(size.y()) + "]");
  require(std::isfinite(resolution) && resolution > 0.0,
          "resolution must be a positive number of metres, got " + formatNumber(resolution));
  require(size.maxCoeff() / resolution < kMaxLatticeIndex, "size / resolution is too large");
  const auto cells = static_cast<double>(rows()) * static_cast<double>(cols());
  require(cells <= static_cast<double>(kMaxGridCells),
          "size / resolution gives " + formatNumber(cells) + " cells, more than the limit of " +
              std::to_string(kMaxGridCells));
  require(max_certainty >= 1 && max_certainty <= 255,
          "max_certainty must lie in [1, 255], got " + std::to_string(max_certainty));
  sensor_noise.validate();
  require(std::isfinite(pose_sigma_position) && pose_sigma_position >= 0.0,
          "pose_sigma_position must be a finite number >= 0 m, got " +
              formatNumber(pose_sigma_position));
  require(
      std::isfinite(pose_sigma_angle) && pose_sigma_angle >= 0.0,
      "pose_sigma_angle must be a finite number >= 0 rad, got " + formatNumber(pose_sigma_angle));
  require(std::isfinite(gate_sigmas) && gate_sigmas > 0.0,
          "gate_sigmas must be a positive number, got " + formatNumber(gate_sigmas));
  require(std::isfinite(gate_margin) && gate_margin >= 0.0,
          "gate_margin must be a finite number >= 0 m, got " + formatNumber(gate_margin));
  require(
      artifact_max_certainty >= 1 && artifact_max_certainty <= 255,
      "artifact_max_certainty must lie in [1, 255], got " + std::to_string(artifact_max_certainty));
  require(std::isfinite(artifact_threshold) && artifact_threshold > 0.0,
          "artifact_threshold must be a positive number of metres, got " +
              formatNumber(artifact_threshold));
  require(neighbourhood_radius >= 1 && neighbourhood_radius <= kMaxNeighbourhoodRadius,
          "neighbourhood_radius must be 1 (3x3) or 2 (5x5), got " +
              std::to_string(neighbourhood_radius));
  const int neighbours = (2 * neighbourhood_radius + 1) * (2 * neighbourhood_radius + 1) - 1;
  require(median_min_neighbours >= 1 && median_min_neighbours <= neighbours,
          "median_min_neighbours must lie in [1, " + std::to_string(neighbours) + "], got " +
              std::to_string(median_min_neighbours));
  require(
      !std::isnan(fill_max_spread) && fill_max_spread > 0.0,
      "fill_max_spread must be a positive number of metres, got " + formatNumber(fill_max_spread));
  require(fill_min_neighbours >= 1 && fill_min_neighbours <= neighbours,
          "fill_min_neighbours must lie in [1, " + std::to_string(neighbours) + "], got " +
              std::to_string(fill_min_neighbours));
}

int ElevationMapParams::rows() const {
  return cellsAlong(size.y(), resolution);
}
int ElevationMapParams::cols() const {
  return cellsAlong(size.x(), resolution);
}

MapSnapshot::MapSnapshot(const GridGeometry& geometry)
    : height(geometry, kNaN), certainty(geometry, 0), inferred(geometry, 0) {}

ElevationMap::ElevationMap(const ElevationMapParams& params, const Eigen::Vector2d& centre,
                           const Eigen::Vector2d& lattice_anchor)
    : params_(params) {
  params_.validate();
  require(lattice_anchor.allFinite(), "lattice anchor must be finite");
  rows_ = params_.rows();
  cols_ = params_.cols();
  inverse_resolution_ = 1.0 / params_.resolution;
  lattice_anchor_ = lattice_anchor;
  const std::size_t cells = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(cols_);
  cells_.assign(cells, Cell{kNaN, 0, 0, 0});
  touched_.reserve(cells);
  corrections_.reserve(cells);
  // Place the window: a fresh map has nothing to clear.
  const Eigen::Vector2d lattice = (centre - lattice_anchor_) * inverse_resolution_;
  require(centre.allFinite() && lattice.cwiseAbs().maxCoeff() < kMaxLatticeIndex,
          "centre must be finite and within 1e9 cells of the lattice anchor");
  first_row_ = std::llround(lattice.y()) - rows_ / 2;
  first_col_ = std::llround(lattice.x()) - cols_ / 2;
  start_row_ = static_cast<int>(floorMod(first_row_, rows_));
  start_col_ = static_cast<int>(floorMod(first_col_, cols_));
  updateWindowOrigin();
}

GridGeometry ElevationMap::windowGeometry() const noexcept {
  GridGeometry g;
  g.rows = rows_;
  g.cols = cols_;
  g.resolution = params_.resolution;
  g.origin = window_origin_;
  return g;
}

Eigen::Vector2d ElevationMap::centre() const noexcept {
  return window_origin_ + params_.resolution * Eigen::Vector2d(cols_ / 2, rows_ / 2);
}

void ElevationMap::updateWindowOrigin() noexcept {
  window_origin_ =
      lattice_anchor_ + params_.resolution * Eigen::Vector2d(static_cast<double>(first_col_),
                                                             static_cast<double>(first_row_));
}

bool ElevationMap::localCell(double x, double y, int& row, int& col) const noexcept {
  // Cell (r, c) covers [centre − res/2, centre + res/2) on each axis, as cellContaining.
  const double u = (x - window_origin_.x()) * inverse_resolution_ + 0.5;
  const double v = (y - window_origin_.y()) * inverse_resolution_ + 0.5;
  if (!(u >= 0.0 && v >= 0.0 && u < cols_ && v < rows_)) return false;
  col = static_cast<int>(u);
  row = static_cast<int>(v);
  return true;
}

std::uint32_t ElevationMap::storageIndex(int local_row, int local_col) const noexcept {
  int r = start_row_ + local_row;
  if (r >= rows_) r -= rows_;
  int c = start_col_ + local_col;
  if (c >= cols_) c -= cols_;
  return static_cast<std::uint32_t>(r) * static_cast<std::uint32_t>(cols_) +
         static_cast<std::uint32_t>(c);
}

void ElevationMap::clearStorageRow(int storage_row) noexcept {
  Cell* row = cells_.data() + static_cast<std::size_t>(storage_row) * cols_;
  for (int c = 0; c < cols_; ++c) {
    row[c].height = kNaN;
    row[c].certainty = 0;
    row[c].inferred = 0;
  }
}

void ElevationMap::clearStorageCol(int storage_col) noexcept {
  for (int r = 0; r < rows_; ++r) {
    Cell& cell = cells_[static_cast<std::size_t>(r) * cols_ + storage_col];
    cell.height = kNaN;
    cell.certainty = 0;
    cell.inferred = 0;
  }
}

bool ElevationMap::moveTo(const Eigen::Vector2d& centre) {
  const Eigen::Vector2d lattice = (centre - lattice_anchor_) * inverse_resolution_;
  require(centre.allFinite() && lattice.cwiseAbs().maxCoeff() < kMaxLatticeIndex,
          "centre must be finite and within 1e9 cells of the lattice anchor");
  const std::int64_t new_first_row = std::llround(lattice.y()) - rows_ / 2;
  const std::int64_t new_first_col = std::llround(lattice.x()) - cols_ / 2;
  const std::int64_t shift_rows = new_first_row - first_row_;
  const std::int64_t shift_cols = new_first_col - first_col_;
  if (shift_rows == 0 && shift_cols == 0) return false;

  if (std::abs(shift_rows) >= rows_ || std::abs(shift_cols) >= cols_) {
    clearCells();
  } else {
    // The storage rows of the lattice rows that leave are where the entering
    // rows will live: clearing them is the whole move.
    for (std::int64_t k = 0; k < std::abs(shift_rows); ++k) {
      const std::int64_t leaving = shift_rows > 0 ? first_row_ + k : first_row_ + rows_ - 1 - k;
      clearStorageRow(static_cast<int>(floorMod(leaving, rows_)));
    }
    for (std::int64_t k = 0; k < std::abs(shift_cols); ++k) {
      const std::int64_t leaving = shift_cols > 0 ? first_col_ + k : first_col_ + cols_ - 1 - k;
      clearStorageCol(static_cast<int>(floorMod(leaving, cols_)));
    }
  }
  first_row_ = new_first_row;
  first_col_ = new_first_col;
  start_row_ = static_cast<int>(floorMod(first_row_, rows_));
  start_col_ = static_cast<int>(floorMod(first_col_, cols_));
  updateWindowOrigin();
  return true;
}

void ElevationMap::clearCells() noexcept {
  for (Cell& cell : cells_) {
    cell.height = kNaN;
    cell.certainty = 0;
    cell.inferred = 0;
  }
}

void ElevationMap::clear() noexcept {
  clearCells();
  totals_ = IntegrationStats{};
}

void ElevationMap::fuse(Cell& cell, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& sensor_origin) noexcept {
  const double z = point.z();
  if (cell.certainty == 0) {
    // Unknown, or only inferred: a measurement always wins.
    cell.height = z;
    cell.certainty = 1;
    cell.inferred = 0;
    return;
  }
  const int c = cell.certainty;
  if (params_.filter == MapFilter::kNone) {
    cell.height = (c * cell.height + z) / (c + 1);
    if (c < kPlainMeanCountCap) cell.certainty = static_cast<std::uint8_t>(c + 1);
    return;
  }
  // Consistency gate: |z − h| ≤ margin + k·σ, compared squared to avoid a root.
  const double excess = std::abs(z - cell.height) - params_.gate_margin;
  bool consistent = excess <= 0.0;
  if (!consistent) {
    const double range_squared = (point - sensor_origin).squaredNorm();
    const double sensor_sigma = params_.sensor_noise.sigmaFromSquaredRange(range_squared);
    const double variance = sensor_sigma * sensor_sigma +
                            params_.pose_sigma_position * params_.pose_sigma_position +
                            range_squared * params_.pose_sigma_angle * params_.pose_sigma_angle;
    consistent = excess * excess <= params_.gate_sigmas * params_.gate_sigmas * variance;
  }
  if (consistent) {
    cell.height = (c * cell.height + z) / (c + 1);
    if (c < params_.max_certainty) cell.certainty = static_cast<std::uint8_t>(c + 1);
  } else if (c == 1) {
    cell.height = z;  // certainty reached 0: the new point replaces the estimate
  } else {
    cell.certainty = static_cast<std::uint8_t>(c - 1);
  }
}

IntegrationStats ElevationMap::integrate(std::span<const Eigen::Vector3d> points,
                                         const Eigen::Vector3d& sensor_origin) {
  IntegrationStats stats;
  if (++scan_ == 0) {
    // Stamps wrapped after 2³² scans: restart them so none looks current.
    for (Cell& cell : cells_)
      cell.stamp = 0;
    scan_ = 1;
  }
  touched_.clear();
  for (const Eigen::Vector3d& point : points) {
    int row = 0;
    int col = 0;
    if (!std::isfinite(point.z()) || !localCell(point.x(), point.y(), row, col)) {
      ++stats.points_outside;
      continue;
    }
    const std::uint32_t index = storageIndex(row, col);
    Cell& cell = cells_[index];
    if (cell.stamp != scan_) {
      cell.stamp = scan_;
      touched_.push_back(index);
    }
    fuse(cell, point, sensor_origin);
    ++stats.points_used;
  }
  stats.cells_touched = static_cast<int>(touched_.size());
  if (params_.filter == MapFilter::kCas) spatialPass(stats);

  totals_.points_used += stats.points_used;
  totals_.points_outside += stats.points_outside;
  totals_.cells_touched += stats.cells_touched;
  totals_.artifacts_corrected += stats.artifacts_corrected;
  totals_.holes_filled += stats.holes_filled;
  return stats;
}

int ElevationMap::integrateContact(const Eigen::Vector3d& contact_point, double footprint_radius) {
  require(contact_point.allFinite(), "foot contact point must be finite");
  require(std::isfinite(footprint_radius) && footprint_radius >= 0.0,
          "foot contact footprint radius must be finite and >= 0");
  int row = 0;
  int col = 0;
  if (!localCell(contact_point.x(), contact_point.y(), row, col)) return 0;
  Cell& under = cells_[storageIndex(row, col)];
  under.height = contact_point.z();
  under.certainty = static_cast<std::uint8_t>(params_.max_certainty);
  under.inferred = 0;
  int written = 1;
  const int reach = static_cast<int>(std::ceil(footprint_radius * inverse_resolution_));
  const double radius_squared = footprint_radius * footprint_radius;
  for (int r = std::max(0, row - reach); r <= std::min(rows_ - 1, row + reach); ++r) {
    for (int c = std::max(0, col - reach); c <= std::min(cols_ - 1, col + reach); ++c) {
      if (r == row && c == col) continue;
      const Eigen::Vector2d centre = window_origin_ + params_.resolution * Eigen::Vector2d(c, r);
      if ((centre - contact_point.head<2>()).squaredNorm() > radius_squared) continue;
      Cell& cell = cells_[storageIndex(r, c)];
      if (!std::isnan(cell.height) && cell.inferred == 0) continue;
      cell.height = contact_point.z();
      cell.certainty = 0;
      cell.inferred = 1;
      ++written;
    }
  }
  return written;
}

bool ElevationMap::neighbourMedian(int row, int col, int min_count, double& median,
                                   double& spread) const noexcept {
  std::array<double, kMaxNeighbours> heights{};
  std::array<int, kMaxNeighbours> weights{};
  int count = 0;
  int total_weight = 0;
  const int radius = params_.neighbourhood_radius;
  for (int dr = -radius; dr <= radius; ++dr) {
    const int r = row + dr;
    if (r < 0 || r >= rows_) continue;
    for (int dc = -radius; dc <= radius; ++dc) {
      const int c = col + dc;
      if ((dr == 0 && dc == 0) || c < 0 || c >= cols_) continue;
      const Cell& cell = cells_[storageIndex(r, c)];
      if (cell.certainty == 0) continue;  // unknown or inferred: not evidence
      // Insertion sort by height while collecting: at most 24 entries.
      int k = count++;
      while (k > 0 && heights[k - 1] > cell.height) {
        heights[k] = heights[k - 1];
        weights[k] = weights[k - 1];
        --k;
      }
      heights[k] = cell.height;
      weights[k] = cell.certainty;
      total_weight += cell.certainty;
    }
  }
  if (count < min_count) return false;
  spread = heights[count - 1] - heights[0];
  // Weighted median: the first height whose cumulative weight reaches half
  // the total; a tie exactly at half averages the two middle heights.
  int cumulative = 0;
  for (int k = 0; k < count; ++k) {
    cumulative += weights[k];
    if (2 * cumulative == total_weight) {
      median = 0.5 * (heights[k] + heights[k + 1]);
      return true;
    }
    if (2 * cumulative > total_weight) {
      median = heights[k];
      return true;
    }
  }
  median = heights[count - 1];
  return true;
}

void ElevationMap::spatialPass(IntegrationStats& stats) noexcept {
  auto localOf = [this](std::uint32_t index, int& row, int& col) {
    const int storage_row = static_cast<int>(index / static_cast<std::uint32_t>(cols_));
    const int storage_col = static_cast<int>(index % static_cast<std::uint32_t>(cols_));
    row = storage_row - start_row_;
    if (row < 0) row += rows_;
    col = storage_col - start_col_;
    if (col < 0) col += cols_;
  };

  // Artifacts: judged against the heights before any correction of this
  // pass, then applied together, so the visiting order does not matter.
  corrections_.clear();
  for (std::uint32_t index : touched_) {
    const Cell& cell = cells_[index];
    if (cell.certainty == 0 || cell.certainty > params_.artifact_max_certainty) continue;
    int row = 0;
    int col = 0;
    localOf(index, row, col);
    double median = 0.0;
    double spread = 0.0;
    if (neighbourMedian(row, col, params_.median_min_neighbours, median, spread) &&
        std::abs(cell.height - median) > params_.artifact_threshold) {
      corrections_.push_back({index, median});
    }
  }
  for (const Correction& correction : corrections_)
    cells_[correction.index].height = correction.height;
  stats.artifacts_corrected = static_cast<int>(corrections_.size());

  // Holes: unknown cells around the touched ones. Inferred cells are not
  // evidence for each other, so filling in place is order-independent.
  const int radius = params_.neighbourhood_radius;
  for (std::uint32_t index : touched_) {
    int row = 0;
    int col = 0;
    localOf(index, row, col);
    for (int dr = -radius; dr <= radius; ++dr) {
      const int r = row + dr;
      if (r < 0 || r >= rows_) continue;
      for (int dc = -radius; dc <= radius; ++dc) {
        const int c = col + dc;
        if (c < 0 || c >= cols_) continue;
        Cell& candidate = cells_[storageIndex(r, c)];
        if (candidate.certainty != 0 || candidate.inferred != 0 || candidate.stamp == scan_)
          continue;
        candidate.stamp = scan_;
        double median = 0.0;
        double spread = 0.0;
        if (neighbourMedian(r, c, params_.fill_min_neighbours, median, spread) &&
            spread <= params_.fill_max_spread) {
          candidate.height = median;
          candidate.inferred = 1;
          ++stats.holes_filled;
        }
      }
    }
  }
}

MapCellState ElevationMap::at(const Eigen::Vector2d& xy) const noexcept {
  int row = 0;
  int col = 0;
  if (!localCell(xy.x(), xy.y(), row, col)) return {kNaN, 0, false};
  const Cell& cell = cells_[storageIndex(row, col)];
  return {cell.height, cell.certainty, cell.inferred != 0};
}

template <typename Write>
void ElevationMap::forEachOverlap(const GridGeometry& target, const Eigen::AlignedBox2d& region,
                                  Write&& write) const {
  // Target cells whose centres lie in the region and can fall inside the
  // window, with one cell of slack each side; the exact test is localCell().
  const double half = 0.5 * params_.resolution;
  const double x_min = std::max(window_origin_.x() - half, region.min().x());
  const double y_min = std::max(window_origin_.y() - half, region.min().y());
  const double x_max =
      std::min(window_origin_.x() - half + cols_ * params_.resolution, region.max().x());
  const double y_max =
      std::min(window_origin_.y() - half + rows_ * params_.resolution, region.max().y());
  if (!(x_min <= x_max && y_min <= y_max)) return;
  auto range = [](double lo, double hi, double origin, double res, int count, int& first,
                  int& last) {
    const double a = std::floor((lo - origin) / res) - 1.0;
    const double b = std::ceil((hi - origin) / res) + 1.0;
    first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count)));
    last = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(count - 1)));
  };
  int j0 = 0, j1 = -1, i0 = 0, i1 = -1;
  range(x_min, x_max, target.origin.x(), target.resolution, target.cols, j0, j1);
  range(y_min, y_max, target.origin.y(), target.resolution, target.rows, i0, i1);
  for (int i = i0; i <= i1; ++i) {
    const double y = target.origin.y() + i * target.resolution;
    if (y < region.min().y() || y > region.max().y()) continue;
    for (int j = j0; j <= j1; ++j) {
      const double x = target.origin.x() + j * target.resolution;
      int row = 0;
      int col = 0;
      if (x < region.min().x() || x > region.max().x() || !localCell(x, y, row, col)) continue;
      write(i, j, cells_[storageIndex(row, col)]);
    }
  }
}

namespace {

void checkSnapshotShape(const MapSnapshot& target) {
  const GridGeometry& g = target.height.geometry();
  if (target.height.empty() || !target.certainty.geometry().sameAs(g) ||
      !target.inferred.geometry().sameAs(g)) {
    throw InputError("map snapshot grids must be non-empty and share one geometry");
  }
}

}  // namespace

void ElevationMap::snapshotInto(MapSnapshot& target) const {
  checkSnapshotShape(target);
  target.height.fill(kNaN);
  target.certainty.fill(0);
  target.inferred.fill(0);
  mergeKnownInto(target);
}

void ElevationMap::mergeKnownInto(MapSnapshot& target) const {
  const double inf = std::numeric_limits<double>::infinity();
  mergeKnownInto(target,
                 Eigen::AlignedBox2d(Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf)));
}

void ElevationMap::mergeKnownInto(MapSnapshot& target, const Eigen::AlignedBox2d& region) const {
  checkSnapshotShape(target);
  forEachOverlap(target.height.geometry(), region, [&target](int i, int j, const Cell& cell) {
    if (cell.certainty == 0 && cell.inferred == 0) return;
    target.height(i, j) = cell.height;
    target.certainty(i, j) = cell.certainty;
    target.inferred(i, j) = cell.inferred;
  });
}

MapSnapshot ElevationMap::snapshot(const GridGeometry& geometry) const {
  MapSnapshot result(geometry);
  mergeKnownInto(result);
  return result;
}

}  // namespace foothold
