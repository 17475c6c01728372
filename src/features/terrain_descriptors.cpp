#include "foothold/features/terrain_descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kCount = kDescriptorCount;

// The block loops are compiled for the baseline ISA, AVX2 and AVX-512 and the
// loader picks the best (as for K1..K4 in terrain_coefficients.cpp). Every
// clone performs the same IEEE operations per cell in the same order (the
// module is built with -ffp-contract=off), so the block and per-cell paths
// agree bit for bit on every machine.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define FOOTHOLD_DESCRIPTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FOOTHOLD_DESCRIPTOR_CLONES
#endif

// Fixed radii of the second and third drop/rise discs [m].
constexpr double kMidRadius = 0.015;
constexpr double kFarRadius = 0.03;
// A radius that is a whole number of cells includes the cells at exactly that
// distance despite rounding in radius / resolution.
constexpr double kRadiusRelativeTolerance = 1e-9;
// Largest margin (in cells) the descriptors may need: a finer map would make
// the offset tables and the per-cell work grow without bound.
constexpr int kMaxPadCells = 64;

// Block half widths of the three window sums and the Chebyshev levels each adds.
constexpr std::array<int, 3> kHalfWidth = {1, 2, 4};
constexpr std::array<double, 3> kOtherCells = {8.0, 24.0, 80.0};

constexpr std::size_t idx(Descriptor d) {
  return static_cast<std::size_t>(d);
}

/// (radius / resolution)², widened by the tolerance: an offset (di, dj) lies
/// within the radius when di² + dj² ≤ this.
double discLimit(double radius, double resolution) noexcept {
  const double q = radius / resolution;
  return q * q * (1.0 + kRadiusRelativeTolerance);
}

int discCells(double radius, double resolution) noexcept {
  return static_cast<int>(std::floor(radius / resolution * (1.0 + kRadiusRelativeTolerance)));
}

/// Distance [m] of offset (di, dj); one expression for both paths.
double offsetDistance(int di, int dj, double resolution) noexcept {
  return resolution * std::sqrt(static_cast<double>(di * di + dj * dj));
}

int chebyshev(int di, int dj) noexcept {
  return std::max(std::abs(di), std::abs(dj));
}

/// Level (0, 1, 2) of a window-sum offset: Chebyshev distance 1, 2, or 3..4.
int sumLevel(int di, int dj) noexcept {
  const int c = chebyshev(di, dj);
  return c <= 1 ? 0 : (c == 2 ? 1 : 2);
}

/// Σ x² over the plane window (x = dj·res), raster order; the same for y.
double planeSecondMoment(int w, double resolution) noexcept {
  double s = 0.0;
  for (int di = -w; di <= w; ++di) {
    for (int dj = -w; dj <= w; ++dj) {
      const double x = dj * resolution;
      s += x * x;
    }
  }
  return s;
}

int padCells(const TerrainDescriptorParams& p, double resolution) noexcept {
  int pad = std::max(kHalfWidth[2], p.plane_half_width);
  pad = std::max(pad, discCells(std::max({p.foot_radius, kMidRadius, kFarRadius}), resolution));
  pad = std::max(pad, discCells(p.edge_max_distance, resolution));
  return pad;
}

void checkPad(const TerrainDescriptorParams& p, double resolution) {
  const double cells = std::max({p.foot_radius, kFarRadius, p.edge_max_distance}) / resolution;
  if (!(cells <= kMaxPadCells)) {
    throw InputError("terrain descriptors: the map's cells (" + std::to_string(resolution) +
                     " m) are too fine for the radii (at most " + std::to_string(kMaxPadCells) +
                     " cells of radius)");
  }
}

void checkCertainty(const HeightGrid& map, const Grid<double>* certainty) {
  if (certainty != nullptr && !certainty->geometry().sameAs(map.geometry())) {
    throw InputError("terrain descriptors: the certainty grid's geometry differs from the map's");
  }
}

inline double heightOrNaN(const HeightGrid& map, int row, int col) noexcept {
  return map.geometry().contains({row, col}) ? map(row, col) : kNaN;
}

/// Certainty of an on-map cell: the grid's value, 0 without a grid or where NaN.
inline double certaintyAt(const Grid<double>* certainty, int row, int col) noexcept {
  if (certainty == nullptr) return 0.0;
  const double c = (*certainty)(row, col);
  return std::isnan(c) ? 0.0 : c;
}

void prepare(DescriptorWorkspace& ws, const TerrainDescriptorParams& p, double resolution) {
  if (ws.prepared_ && ws.resolution_ == resolution && ws.params_.foot_radius == p.foot_radius &&
      ws.params_.plane_half_width == p.plane_half_width &&
      ws.params_.edge_threshold == p.edge_threshold &&
      ws.params_.edge_max_distance == p.edge_max_distance) {
    return;
  }
  checkPad(p, resolution);
  ws.prepared_ = false;
  ws.params_ = p;
  ws.resolution_ = resolution;
  ws.pad_ = padCells(p, resolution);

  const std::array<double, 3> radii = {p.foot_radius, kMidRadius, kFarRadius};
  const double disc_limit =
      discLimit(std::max({p.foot_radius, kMidRadius, kFarRadius}), resolution);
  const double edge_limit = discLimit(p.edge_max_distance, resolution);
  ws.disc_.clear();
  ws.edge_.clear();
  const int pad = ws.pad_;
  for (int di = -pad; di <= pad; ++di) {
    for (int dj = -pad; dj <= pad; ++dj) {
      const double r2 = static_cast<double>(di * di + dj * dj);
      const double d = offsetDistance(di, dj, resolution);
      if (r2 <= disc_limit && (di != 0 || dj != 0)) ws.disc_.push_back({di, dj, r2});
      if (r2 <= edge_limit && (di != 0 || dj != 0)) ws.edge_.push_back({di, dj, d});
    }
  }
  // By distance (r² for the discs, exact in integers), ties in raster order.
  const auto by_distance = [](const DescriptorWorkspace::Offset& a,
                              const DescriptorWorkspace::Offset& b) {
    return a.distance < b.distance;
  };
  std::stable_sort(ws.disc_.begin(), ws.disc_.end(), by_distance);
  std::stable_sort(ws.edge_.begin(), ws.edge_.end(), by_distance);
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double limit = discLimit(radii[k], resolution);
    std::size_t end = 0;
    while (end < ws.disc_.size() && ws.disc_[end].distance <= limit)
      ++end;
    ws.disc_end_[k] = static_cast<int>(end);
  }
  ws.edge_level_end_.clear();
  for (std::size_t k = 0; k < ws.edge_.size(); ++k) {
    if (k + 1 == ws.edge_.size() || ws.edge_[k + 1].distance != ws.edge_[k].distance) {
      ws.edge_level_end_.push_back(k + 1);
    }
  }
  ws.prepared_ = true;
}

// Row accumulators of the block kernel, one array of `cols` doubles each.
enum Acc : std::size_t { kSum, kAbs, kMin, kMax, kSz, kSx, kSy, kSs, kDist, kAccCount };

struct RowContext {
  const double* zc;  // centre heights of the row (inside the padded block)
  std::ptrdiff_t stride;
  int cols;
  double* acc;  // kAccCount × cols
  std::array<double*, kCount> out;
};

FOOTHOLD_DESCRIPTOR_CLONES
void windowSumsRow(const RowContext& row, int half_width_max) {
  const int n = row.cols;
  double* __restrict s = row.acc + kSum * n;
  double* __restrict a = row.acc + kAbs * n;
  const double* __restrict zc = row.zc;
  for (int j = 0; j < n; ++j) {
    s[j] = 0.0;
    a[j] = 0.0;
  }
  for (int level = 0; level < 3; ++level) {
    for (int di = -half_width_max; di <= half_width_max; ++di) {
      for (int dj = -half_width_max; dj <= half_width_max; ++dj) {
        if ((di == 0 && dj == 0) || sumLevel(di, dj) != level) continue;
        const double* __restrict zn = zc + di * row.stride + dj;
        for (int j = 0; j < n; ++j) {
          const double d = zc[j] - zn[j];
          s[j] += d;
          a[j] += std::fabs(d);
        }
      }
    }
    double* __restrict k1 = row.out[2 * level];
    double* __restrict k2 = row.out[2 * level + 1];
    const double m = kOtherCells[level];
    for (int j = 0; j < n; ++j) {
      k1[j] = s[j] / m;
      k2[j] = a[j] / m;
    }
  }
}

FOOTHOLD_DESCRIPTOR_CLONES
void dropRiseRow(const RowContext& row, const DescriptorWorkspace& ws) {
  const int n = row.cols;
  double* __restrict mn = row.acc + kMin * n;
  double* __restrict mx = row.acc + kMax * n;
  const double* __restrict zc = row.zc;
  for (int j = 0; j < n; ++j) {
    mn[j] = zc[j];
    mx[j] = zc[j];
  }
  int begin = 0;
  for (int k = 0; k < 3; ++k) {
    for (int o = begin; o < ws.disc_end_[k]; ++o) {
      const double* __restrict zn = zc + ws.disc_[o].di * row.stride + ws.disc_[o].dj;
      // NaN neighbours fail both comparisons and are skipped; a NaN centre
      // stays NaN.
      for (int j = 0; j < n; ++j) {
        const double v = zn[j];
        mn[j] = v < mn[j] ? v : mn[j];
        mx[j] = v > mx[j] ? v : mx[j];
      }
    }
    begin = std::max(begin, ws.disc_end_[k]);
    double* __restrict drop = row.out[idx(Descriptor::kDropFoot) + 2 * k];
    double* __restrict rise = row.out[idx(Descriptor::kRiseFoot) + 2 * k];
    for (int j = 0; j < n; ++j) {
      drop[j] = zc[j] - mn[j];
      rise[j] = mx[j] - zc[j];
    }
  }
}

FOOTHOLD_DESCRIPTOR_CLONES
void planeRow(const RowContext& row, int w, double resolution, double second_moment) {
  const int n = row.cols;
  double* __restrict sz = row.acc + kSz * n;
  double* __restrict sx = row.acc + kSx * n;
  double* __restrict sy = row.acc + kSy * n;
  double* __restrict ss = row.acc + kSs * n;
  const double* __restrict zc = row.zc;
  for (int j = 0; j < n; ++j) {
    sz[j] = 0.0;
    sx[j] = 0.0;
    sy[j] = 0.0;
    ss[j] = 0.0;
  }
  const double cells = static_cast<double>((2 * w + 1) * (2 * w + 1));
  for (int di = -w; di <= w; ++di) {
    for (int dj = -w; dj <= w; ++dj) {
      const double x = dj * resolution;
      const double y = di * resolution;
      const double* __restrict zn = zc + di * row.stride + dj;
      for (int j = 0; j < n; ++j) {
        const double d = zn[j] - zc[j];
        sz[j] += d;
        sx[j] += x * d;
        sy[j] += y * d;
      }
    }
  }
  // Gradient and mean in place of the sums.
  for (int j = 0; j < n; ++j) {
    sx[j] = sx[j] / second_moment;
    sy[j] = sy[j] / second_moment;
    sz[j] = sz[j] / cells;
  }
  for (int di = -w; di <= w; ++di) {
    for (int dj = -w; dj <= w; ++dj) {
      const double x = dj * resolution;
      const double y = di * resolution;
      const double* __restrict zn = zc + di * row.stride + dj;
      for (int j = 0; j < n; ++j) {
        const double e = zn[j] - zc[j] - sx[j] * x - sy[j] * y - sz[j];
        ss[j] += e * e;
      }
    }
  }
  double* __restrict slope = row.out[idx(Descriptor::kSlope)];
  double* __restrict rms = row.out[idx(Descriptor::kPlaneRms)];
  for (int j = 0; j < n; ++j) {
    rms[j] = std::sqrt(ss[j] / cells);
  }
  for (int j = 0; j < n; ++j) {
    slope[j] = std::atan(std::sqrt(sx[j] * sx[j] + sy[j] * sy[j]));
  }
}

// Columns per edge-search chunk: the search stops for a chunk once every
// cell in it has found an edge nearer than the next distance.
constexpr int kEdgeChunk = 32;

FOOTHOLD_DESCRIPTOR_CLONES
void edgeRow(const RowContext& row, const DescriptorWorkspace& ws) {
  const int n = row.cols;
  double* __restrict dist = row.acc + kDist * n;
  const double* __restrict zc = row.zc;
  const double none = ws.params_.edge_max_distance;
  const double t = ws.params_.edge_threshold;
  for (int j0 = 0; j0 < n; j0 += kEdgeChunk) {
    const int j1 = std::min(n, j0 + kEdgeChunk);
    for (int j = j0; j < j1; ++j)
      dist[j] = none;
    std::size_t o = 0;
    for (std::size_t level_end : ws.edge_level_end_) {
      const double d = ws.edge_[o].distance;
      for (; o < level_end; ++o) {
        const double* __restrict zn = zc + ws.edge_[o].di * row.stride + ws.edge_[o].dj;
        for (int j = j0; j < j1; ++j) {
          const double candidate = std::fabs(zn[j] - zc[j]) > t ? d : none;
          dist[j] = candidate < dist[j] ? candidate : dist[j];
        }
      }
      bool done = true;
      for (int j = j0; j < j1; ++j) {
        done = done && (dist[j] <= d || zc[j] != zc[j]);
      }
      if (done) break;
    }
    double* __restrict out = row.out[idx(Descriptor::kEdgeDistance)];
    for (int j = j0; j < j1; ++j) {
      out[j] = dist[j] + (zc[j] - zc[j]);  // NaN when the centre is unknown
    }
  }
}

}  // namespace

const std::array<std::string_view, kDescriptorCount>& descriptorNames() noexcept {
  static constexpr std::array<std::string_view, kDescriptorCount> kNames = {
      "k1_3x3",    "k2_3x3",    "k1_5x5",        "k2_5x5",     "k1_9x9",     "k2_9x9",
      "drop_foot", "rise_foot", "drop_r15mm",    "rise_r15mm", "drop_r30mm", "rise_r30mm",
      "slope",     "plane_rms", "edge_distance", "certainty"};
  return kNames;
}

void TerrainDescriptorParams::validate() const {
  const auto check = [](bool ok, const std::string& what, double value) {
    if (!ok) {
      throw InputError("terrain descriptors: " + what + ", got " + std::to_string(value));
    }
  };
  check(std::isfinite(foot_radius) && foot_radius > 0.0 && foot_radius <= 0.1,
        "foot_radius must be in (0, 0.1] m", foot_radius);
  check(plane_half_width >= 1 && plane_half_width <= 10, "plane_half_width must be in [1, 10]",
        plane_half_width);
  check(std::isfinite(edge_threshold) && edge_threshold > 0.0 && edge_threshold <= 1.0,
        "edge_threshold must be in (0, 1] m", edge_threshold);
  check(std::isfinite(edge_max_distance) && edge_max_distance > 0.0 && edge_max_distance <= 0.2,
        "edge_max_distance must be in (0, 0.2] m", edge_max_distance);
}

DescriptorVector computeDescriptors(const HeightGrid& map, const Grid<double>* certainty,
                                    CellIndex cell, const TerrainDescriptorParams& params) {
  params.validate();
  checkCertainty(map, certainty);
  DescriptorVector out;
  out.fill(kNaN);
  if (!map.geometry().contains(cell)) return out;
  const double res = map.resolution();
  checkPad(params, res);
  const int i = cell.row, j = cell.col;
  const double zc = map(i, j);
  out[idx(Descriptor::kCertainty)] = certaintyAt(certainty, i, j);

  // Window sums, level by level, raster order within a level.
  double s = 0.0, a = 0.0;
  for (int level = 0; level < 3; ++level) {
    const int h = kHalfWidth[2];
    for (int di = -h; di <= h; ++di) {
      for (int dj = -h; dj <= h; ++dj) {
        if ((di == 0 && dj == 0) || sumLevel(di, dj) != level) continue;
        const double d = zc - heightOrNaN(map, i + di, j + dj);
        s += d;
        a += std::fabs(d);
      }
    }
    out[2 * level] = s / kOtherCells[level];
    out[2 * level + 1] = a / kOtherCells[level];
  }

  // Drop and rise: min and max are exact, so the order does not matter.
  const std::array<double, 3> radii = {params.foot_radius, kMidRadius, kFarRadius};
  for (int k = 0; k < 3; ++k) {
    const int r = discCells(radii[k], res);
    const double limit = discLimit(radii[k], res);
    double mn = zc, mx = zc;
    for (int di = -r; di <= r; ++di) {
      for (int dj = -r; dj <= r; ++dj) {
        if (static_cast<double>(di * di + dj * dj) > limit) continue;
        const double v = heightOrNaN(map, i + di, j + dj);
        mn = v < mn ? v : mn;
        mx = v > mx ? v : mx;
      }
    }
    out[idx(Descriptor::kDropFoot) + 2 * k] = zc - mn;
    out[idx(Descriptor::kRiseFoot) + 2 * k] = mx - zc;
  }

  // Plane fit: z − z_c = g_x·x + g_y·y + c over the window, x, y about the cell.
  {
    const int w = params.plane_half_width;
    const double second_moment = planeSecondMoment(w, res);
    const double cells = static_cast<double>((2 * w + 1) * (2 * w + 1));
    double sz = 0.0, sx = 0.0, sy = 0.0;
    for (int di = -w; di <= w; ++di) {
      for (int dj = -w; dj <= w; ++dj) {
        const double x = dj * res;
        const double y = di * res;
        const double d = heightOrNaN(map, i + di, j + dj) - zc;
        sz += d;
        sx += x * d;
        sy += y * d;
      }
    }
    const double gx = sx / second_moment;
    const double gy = sy / second_moment;
    const double c = sz / cells;
    double ss = 0.0;
    for (int di = -w; di <= w; ++di) {
      for (int dj = -w; dj <= w; ++dj) {
        const double x = dj * res;
        const double y = di * res;
        const double e = heightOrNaN(map, i + di, j + dj) - zc - gx * x - gy * y - c;
        ss += e * e;
      }
    }
    out[idx(Descriptor::kPlaneRms)] = std::sqrt(ss / cells);
    out[idx(Descriptor::kSlope)] = std::atan(std::sqrt(gx * gx + gy * gy));
  }

  // Edge distance: nearest cell within the search radius differing by more
  // than the threshold; the radius itself when there is none.
  {
    const double none = params.edge_max_distance;
    const int r = discCells(none, res);
    const double limit = discLimit(none, res);
    double dist = none;
    for (int di = -r; di <= r; ++di) {
      for (int dj = -r; dj <= r; ++dj) {
        if ((di == 0 && dj == 0) || static_cast<double>(di * di + dj * dj) > limit) continue;
        const double v = heightOrNaN(map, i + di, j + dj);
        const double candidate =
            std::fabs(v - zc) > params.edge_threshold ? offsetDistance(di, dj, res) : none;
        dist = candidate < dist ? candidate : dist;
      }
    }
    out[idx(Descriptor::kEdgeDistance)] = dist + (zc - zc);
  }
  return out;
}

void computeDescriptorBlock(const HeightGrid& map, const Grid<double>* certainty, CellIndex first,
                            int rows, int cols, const TerrainDescriptorParams& params,
                            DescriptorWorkspace& ws, DescriptorBlock& out) {
  params.validate();
  if (map.empty()) throw InputError("terrain descriptors: the map is empty");
  checkCertainty(map, certainty);
  if (rows < 1 || cols < 1 ||
      static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > kMaxGridCells) {
    throw InputError("terrain descriptors: block of " + std::to_string(rows) + " x " +
                     std::to_string(cols) + " cells");
  }
  const double res = map.resolution();
  prepare(ws, params, res);

  const int pad = ws.pad_;
  const int width = cols + 2 * pad;
  const std::size_t padded_cells =
      static_cast<std::size_t>(rows + 2 * pad) * static_cast<std::size_t>(width);
  if (ws.padded_.size() < padded_cells) ws.padded_.resize(padded_cells);
  const std::size_t acc_cells = kAccCount * static_cast<std::size_t>(cols);
  if (ws.accumulators_.size() < acc_cells) ws.accumulators_.resize(acc_cells);
  out.first = first;
  out.rows = rows;
  out.cols = cols;
  if (out.values.size() != kCount * out.cellCount()) out.values.resize(kCount * out.cellCount());

  // The block plus its margin, NaN off the map.
  const GridGeometry& g = map.geometry();
  for (int r = 0; r < rows + 2 * pad; ++r) {
    double* dst = ws.padded_.data() + static_cast<std::size_t>(r) * width;
    const int i = first.row - pad + r;
    const int j_begin = first.col - pad;
    if (i < 0 || i >= g.rows) {
      std::fill(dst, dst + width, kNaN);
      continue;
    }
    const int lo = std::clamp(-j_begin, 0, width);           // first column on the map
    const int hi = std::clamp(g.cols - j_begin, lo, width);  // one past the last
    std::fill(dst, dst + lo, kNaN);
    if (hi > lo) std::copy_n(&map(i, j_begin + lo), hi - lo, dst + lo);
    std::fill(dst + hi, dst + width, kNaN);
  }

  const int w = params.plane_half_width;
  const double second_moment = planeSecondMoment(w, res);
  const std::size_t cells = out.cellCount();
  for (int r = 0; r < rows; ++r) {
    RowContext row;
    row.zc = ws.padded_.data() + static_cast<std::size_t>(r + pad) * width + pad;
    row.stride = width;
    row.cols = cols;
    row.acc = ws.accumulators_.data();
    for (std::size_t d = 0; d < kCount; ++d) {
      row.out[d] = out.values.data() + d * cells + static_cast<std::size_t>(r) * cols;
    }
    windowSumsRow(row, kHalfWidth[2]);
    dropRiseRow(row, ws);
    planeRow(row, w, res, second_moment);
    edgeRow(row, ws);

    // Certainty; and every descriptor NaN for cells off the map.
    const int i = first.row + r;
    double* cert = row.out[idx(Descriptor::kCertainty)];
    for (int c = 0; c < cols; ++c) {
      const int j = first.col + c;
      if (g.contains({i, j})) {
        cert[c] = certaintyAt(certainty, i, j);
      } else {
        for (std::size_t d = 0; d < kCount; ++d)
          row.out[d][c] = kNaN;
      }
    }
  }
}

void computeDescriptorMap(const HeightGrid& map, const Grid<double>* certainty,
                          const TerrainDescriptorParams& params, DescriptorWorkspace& workspace,
                          DescriptorBlock& out) {
  if (map.empty()) throw InputError("terrain descriptors: the map is empty");
  computeDescriptorBlock(map, certainty, {0, 0}, map.rows(), map.cols(), params, workspace, out);
}

}  // namespace foothold
