#include "foothold/features/terrain_descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "arctan.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

using features_detail::arctanNonNegative;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kCount = kDescriptorCount;

// The block loops are compiled for the baseline ISA, AVX2 and AVX-512 and the
// loader picks the best (as for K1..K4 in terrain_coefficients.cpp). Every
// clone performs the same IEEE operations per cell in the same order (the
// module is built with -ffp-contract=off), so the block and per-cell paths
// agree bit for bit on every machine.
// Clang 14 refuses 32-byte vector arguments in the baseline clone even where
// the vector functions are always inlined, so a clang build (scripts/fuzz)
// runs the baseline code only: the same operations, slower.
#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__) && !defined(__clang__)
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

// Distances between the edge search's tests of the running extremes.
constexpr std::size_t kLevelsPerTest = 4;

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

/// Level (0, 1, 2) of a window-sum offset: Chebyshev distance 1, 2, or 3..4.
constexpr int sumLevel(int di, int dj) noexcept {
  const int c = std::max(di < 0 ? -di : di, dj < 0 ? -dj : dj);
  return c <= 1 ? 0 : (c == 2 ? 1 : 2);
}

struct CellOffset {
  int di = 0;
  int dj = 0;
};

/// The 80 window-sum offsets in the order of the sums: level by level,
/// raster order within a level (ends at kLevelEnd).
constexpr std::array<int, 3> kLevelEnd = {8, 24, 80};
constexpr std::array<CellOffset, 80> kSumOffsets = [] {
  std::array<CellOffset, 80> offsets{};
  std::size_t k = 0;
  const int h = kHalfWidth[2];
  for (int level = 0; level < 3; ++level) {
    for (int di = -h; di <= h; ++di) {
      for (int dj = -h; dj <= h; ++dj) {
        if ((di != 0 || dj != 0) && sumLevel(di, dj) == level) offsets[k++] = {di, dj};
      }
    }
  }
  return offsets;
}();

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

void checkCertainty(const HeightGrid& map, const CertaintyGrid* certainty) {
  if (certainty != nullptr && !certainty->geometry().sameAs(map.geometry())) {
    throw InputError("terrain descriptors: the certainty grid's geometry differs from the map's");
  }
}

inline double heightOrNaN(const HeightGrid& map, int row, int col) noexcept {
  return map.geometry().contains({row, col}) ? map(row, col) : kNaN;
}

/// Certainty of an on-map cell: the grid's value, 0 without a grid.
inline double certaintyAt(const CertaintyGrid* certainty, int row, int col) noexcept {
  return certainty == nullptr ? 0.0 : static_cast<double>((*certainty)(row, col));
}

// A sensor map has unknown cells, and one of them would make the window
// means and the plane of every cell within 4 cells NaN: a single shadow
// would hide up to 81 candidate footholds. So where a neighbourhood is
// incomplete, the means and the plane are taken over its known cells,
// provided at least half of them are known. Both paths call these for
// exactly the cells whose complete-window result is NaN, so they still
// agree bit for bit; a complete window never comes here.

/// The six window means over the known cells (`height(di, dj)`: the height
/// at that offset, NaN when unknown or off the map), level by level in the
/// order of the complete sums; NaN for a level with fewer than half of its
/// cells known.
template <class Height>
std::array<double, 6> partialWindowMeans(const Height& height, double zc) noexcept {
  std::array<double, 6> out{};
  double s = 0.0, a = 0.0;
  int known = 0;
  std::size_t k = 0;
  for (int level = 0; level < 3; ++level) {
    for (; k < static_cast<std::size_t>(kLevelEnd[level]); ++k) {
      const double z = height(kSumOffsets[k].di, kSumOffsets[k].dj);
      if (std::isnan(z)) continue;
      const double d = zc - z;
      s += d;
      a += std::fabs(d);
      ++known;
    }
    const bool enough = 2.0 * known >= kOtherCells[level];
    out[2 * level] = enough ? s / known : kNaN;
    out[2 * level + 1] = enough ? a / known : kNaN;
  }
  return out;
}

/// {slope, plane_rms} of the least-squares plane through the known cells of
/// the (2w+1)² window (the general normal equations: the known cells are
/// not symmetric about the centre); NaN with fewer than half known.
template <class Height>
std::array<double, 2> partialPlane(const Height& height, double zc, int w,
                                   double resolution) noexcept {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
  double sd = 0.0, sxd = 0.0, syd = 0.0, sdd = 0.0;
  for (int di = -w; di <= w; ++di) {
    for (int dj = -w; dj <= w; ++dj) {
      const double z = height(di, dj);
      if (std::isnan(z)) continue;
      const double x = dj * resolution;
      const double y = di * resolution;
      const double d = z - zc;
      n += 1.0;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
      sd += d;
      sxd += x * d;
      syd += y * d;
      sdd += d * d;
    }
  }
  const double cells = static_cast<double>((2 * w + 1) * (2 * w + 1));
  if (!(2.0 * n >= cells)) return {kNaN, kNaN};
  // Centred moments: the plane through the known cells' centroid.
  const double mx = sx / n, my = sy / n, md = sd / n;
  const double cxx = sxx - sx * mx, cyy = syy - sy * my, cxy = sxy - sx * my;
  const double cxd = sxd - sx * md, cyd = syd - sy * md, cdd = sdd - sd * md;
  const double det = cxx * cyy - cxy * cxy;
  // More than half of a (2w+1)² window never lies on one line; kept as a guard.
  if (!(det > 1e-9 * cxx * cyy)) return {kNaN, kNaN};
  const double gx = (cyy * cxd - cxy * cyd) / det;
  const double gy = (cxx * cyd - cxy * cxd) / det;
  const double ss = cdd - gx * cxd - gy * cyd;
  return {arctanNonNegative(std::sqrt(gx * gx + gy * gy)), std::sqrt((ss < 0.0 ? 0.0 : ss) / n)};
}

/// Where the centre is known but a complete-window result is NaN (an
/// unknown or off-map cell in the window), the means and the plane over the
/// known cells instead (the block kernels do the same on vectors:
/// knownCellMeansChunk, knownCellPlane). `out[d * stride]` is descriptor d
/// of the cell.
template <class Height>
void completeFromKnownCells(const Height& height, double zc, int w, double resolution, double* out,
                            std::size_t stride) noexcept {
  if (std::isnan(zc)) return;
  if (std::isnan(out[idx(Descriptor::kK1Mean9x9) * stride])) {
    const std::array<double, 6> means = partialWindowMeans(height, zc);
    for (std::size_t d = 0; d < means.size(); ++d)
      out[d * stride] = means[d];
  }
  if (std::isnan(out[idx(Descriptor::kSlope) * stride]) ||
      std::isnan(out[idx(Descriptor::kPlaneRms) * stride])) {
    const std::array<double, 2> plane = partialPlane(height, zc, w, resolution);
    out[idx(Descriptor::kSlope) * stride] = plane[0];
    out[idx(Descriptor::kPlaneRms) * stride] = plane[1];
  }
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
  const double reach_limit = std::max(disc_limit, edge_limit);
  ws.reach_.clear();
  const int pad = ws.pad_;
  for (int di = -pad; di <= pad; ++di) {
    for (int dj = -pad; dj <= pad; ++dj) {
      const double r2 = static_cast<double>(di * di + dj * dj);
      if (r2 <= reach_limit && (di != 0 || dj != 0)) ws.reach_.push_back({di, dj, r2});
    }
  }
  // By distance (r², exact in integers), ties in raster order.
  std::stable_sort(ws.reach_.begin(), ws.reach_.end(),
                   [](const DescriptorWorkspace::Offset& a, const DescriptorWorkspace::Offset& b) {
                     return a.r2 < b.r2;
                   });
  ws.level_end_.clear();
  ws.level_distance_.clear();
  ws.edge_levels_ = 0;
  for (std::size_t k = 0; k < ws.reach_.size(); ++k) {
    const auto& o = ws.reach_[k];
    if (k + 1 < ws.reach_.size() && ws.reach_[k + 1].r2 == o.r2) continue;
    ws.level_end_.push_back(k + 1);
    // As computeDescriptors takes the nearer of an edge's distance and the
    // search radius.
    const double d = offsetDistance(o.di, o.dj, resolution);
    ws.level_distance_.push_back(d < p.edge_max_distance ? d : p.edge_max_distance);
    if (o.r2 <= edge_limit) ws.edge_levels_ = ws.level_end_.size();
  }
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double limit = discLimit(radii[k], resolution);
    std::size_t levels = 0;
    while (levels < ws.level_end_.size() && ws.reach_[ws.level_end_[levels] - 1].r2 <= limit)
      ++levels;
    ws.disc_levels_[k] = levels;
  }
  // Ranges of levels tested at once by the edge search: they end where a
  // disc or the edge radius does, and every kLevelsPerTest levels.
  ws.range_end_.clear();
  const std::size_t level_count = ws.level_end_.size();
  for (std::size_t end = 1; end <= level_count; ++end) {
    const bool disc_end =
        std::find(ws.disc_levels_.begin(), ws.disc_levels_.end(), end) != ws.disc_levels_.end();
    if (disc_end || end == ws.edge_levels_ || end % kLevelsPerTest == 0 || end == level_count) {
      ws.range_end_.push_back(end);
    }
  }
  ws.stride_ = 0;
  ws.prepared_ = true;
}

/// Offset tables into a padded block of row stride `stride`.
void setStride(DescriptorWorkspace& ws, std::ptrdiff_t stride) {
  if (ws.stride_ == stride) return;
  ws.sum_offsets_.clear();
  for (const CellOffset& o : kSumOffsets)
    ws.sum_offsets_.push_back(o.di * stride + o.dj);
  ws.reach_offsets_.clear();
  for (const auto& o : ws.reach_)
    ws.reach_offsets_.push_back(o.di * stride + o.dj);
  ws.plane_offsets_.clear();
  const int w = ws.params_.plane_half_width;
  for (int di = -w; di <= w; ++di)
    for (int dj = -w; dj <= w; ++dj)
      ws.plane_offsets_.push_back(di * stride + dj);
  ws.stride_ = stride;
}

// The block kernels work on chunks of kChunk adjacent cells of one row, held
// in registers as GCC vectors of four or eight doubles while every offset of a
// neighbourhood is visited; the padded block is wide enough that a chunk
// never needs a bounds check. Vector operations are element-wise IEEE
// operations, so each cell sees exactly the arithmetic of
// computeDescriptors, in the same order.
// The vectors must never cross a non-inlined call: a function compiled for
// the baseline instruction set passes 32-byte vectors in memory, a clone for
// AVX2 in registers, and an unoptimised build does not inline by itself. So
// every vector function below is always inlined into its caller's clone, and the ABI
// note GCC gives for 32-byte vectors in the baseline clone does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
#define FOOTHOLD_VEC_INLINE [[gnu::always_inline]] inline
typedef double Vec __attribute__((vector_size(32)));
constexpr int kLanes = 4;
constexpr int kVecs = 4;  // vectors per chunk
constexpr int kChunk = kLanes * kVecs;
// Eight lanes for every kernel (the known-cell plane, rarely needed, takes
// four): one register on AVX-512, two or four elsewhere.
typedef double Vec8 __attribute__((vector_size(64)));
typedef long long VecMask8 __attribute__((vector_size(64)));
constexpr int kLanes8 = 8;
constexpr int kVecs8 = kChunk / kLanes8;

template <class V>
FOOTHOLD_VEC_INLINE V loadAs(const double* p) noexcept {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
FOOTHOLD_VEC_INLINE void store(double* p, V v) noexcept {
  std::memcpy(p, &v, sizeof v);
}
template <class V>
FOOTHOLD_VEC_INLINE V broadcastAs(double x) noexcept {
  V v;
  for (std::size_t l = 0; l < sizeof(V) / sizeof(double); ++l)
    v[l] = x;
  return v;
}
/// |v| lane by lane: the sign bit cleared, as std::fabs does.
template <class V, class Mask>
FOOTHOLD_VEC_INLINE V magnitude(V v) noexcept {
  Mask mask;
  for (std::size_t l = 0; l < sizeof(V) / sizeof(double); ++l)
    mask[l] = 0x7fffffffffffffffLL;
  return reinterpret_cast<V>(reinterpret_cast<Mask>(v) & mask);
}
FOOTHOLD_VEC_INLINE Vec load(const double* p) noexcept {
  return loadAs<Vec>(p);
}
FOOTHOLD_VEC_INLINE Vec8 load8(const double* p) noexcept {
  return loadAs<Vec8>(p);
}
FOOTHOLD_VEC_INLINE Vec broadcast(double x) noexcept {
  return broadcastAs<Vec>(x);
}
FOOTHOLD_VEC_INLINE Vec8 broadcast8(double x) noexcept {
  return broadcastAs<Vec8>(x);
}
FOOTHOLD_VEC_INLINE Vec8 vabs8(Vec8 v) noexcept {
  return magnitude<Vec8, VecMask8>(v);
}
/// The largest lane of a chunk's vectors (no NaN among them).
FOOTHOLD_VEC_INLINE double largestLane(const Vec8* v) noexcept {
  Vec8 m = v[0];
  for (int k = 1; k < kVecs8; ++k)
    m = v[k] > m ? v[k] : m;
  double largest = m[0];
  for (int l = 1; l < kLanes8; ++l)
    largest = m[l] > largest ? m[l] : largest;
  return largest;
}

// Row output layout: descriptor d of padded column j at out[d·cols + j].
struct RowContext {
  const double* zc;  // first centre height of the row in the padded block
  int chunks;        // kChunk-wide chunks in the row
  double* out;       // the row buffer, or the row in the block's output
  std::size_t cols;  // distance between descriptors in `out`
};

/// The sum of a chunk's lanes: NaN when a lane is NaN or infinite.
FOOTHOLD_VEC_INLINE double sumOfLanes(const Vec8* v) noexcept {
  Vec8 sum = v[0];
  for (int k = 1; k < kVecs8; ++k)
    sum += v[k];
  double total = 0.0;
  for (int l = 0; l < kLanes8; ++l)
    total += sum[l] * 0.0;
  return total;
}

/// The window means of chunk q over the known cells of each window, as
/// partialWindowMeans() takes them: an unknown cell adds 0 to the sums (and
/// s + 0 = s: a sum that starts at +0 is never −0), and a level with fewer
/// than half of its cells known is NaN. A complete window gives its sums
/// divided by the same count as before.
FOOTHOLD_VEC_INLINE void knownCellMeansChunk(const RowContext& row, const DescriptorWorkspace& ws,
                                             int q) noexcept {
  const std::ptrdiff_t* offsets = ws.sum_offsets_.data();
  const double* zc = row.zc + q * kChunk;
  const Vec8 zero = broadcast8(0.0), one = broadcast8(1.0), nan = broadcast8(kNaN);
  Vec8 c[kVecs8], s[kVecs8], a[kVecs8], n[kVecs8];
  for (int v = 0; v < kVecs8; ++v) {
    c[v] = load8(zc + v * kLanes8);
    s[v] = zero;
    a[v] = zero;
    n[v] = zero;
  }
  int o = 0;
  for (int level = 0; level < 3; ++level) {
    for (; o < kLevelEnd[level]; ++o) {
      const double* zn = zc + offsets[o];
      for (int v = 0; v < kVecs8; ++v) {
        const Vec8 x = load8(zn + v * kLanes8);
        const Vec8 d = x == x ? c[v] - x : zero;
        s[v] += d;
        a[v] += vabs8(d);
        n[v] += x == x ? one : zero;
      }
    }
    double* k1 = row.out + static_cast<std::size_t>(2 * level) * row.cols + q * kChunk;
    double* k2 = k1 + row.cols;
    const Vec8 m = broadcast8(kOtherCells[level]);
    for (int v = 0; v < kVecs8; ++v) {
      store(k1 + v * kLanes8, n[v] + n[v] >= m ? s[v] / n[v] : nan);
      store(k2 + v * kLanes8, n[v] + n[v] >= m ? a[v] / n[v] : nan);
    }
  }
}

FOOTHOLD_DESCRIPTOR_CLONES
void windowSumsRow(const RowContext& row, const DescriptorWorkspace& ws) {
  const std::ptrdiff_t* offsets = ws.sum_offsets_.data();
  for (int q = 0; q < row.chunks; ++q) {
    const double* zc = row.zc + q * kChunk;
    Vec8 c[kVecs8], s[kVecs8], a[kVecs8];
    for (int v = 0; v < kVecs8; ++v) {
      c[v] = load8(zc + v * kLanes8);
      s[v] = broadcast8(0.0);
      a[v] = broadcast8(0.0);
    }
    int o = 0;
    for (int level = 0; level < 3; ++level) {
      for (; o < kLevelEnd[level]; ++o) {
        const double* zn = zc + offsets[o];
        for (int v = 0; v < kVecs8; ++v) {
          const Vec8 d = c[v] - load8(zn + v * kLanes8);
          s[v] += d;
          a[v] += vabs8(d);
        }
      }
      double* k1 = row.out + static_cast<std::size_t>(2 * level) * row.cols + q * kChunk;
      double* k2 = k1 + row.cols;
      const Vec8 m = broadcast8(kOtherCells[level]);
      for (int v = 0; v < kVecs8; ++v) {
        store(k1 + v * kLanes8, s[v] / m);
        store(k2 + v * kLanes8, a[v] / m);
      }
    }
    // An unknown cell in some window makes its sums NaN: then the chunk's
    // means are taken again over the known cells.
    if (std::isnan(sumOfLanes(s))) knownCellMeansChunk(row, ws, q);
  }
}

/// The plane over the known cells of the windows of four cells, as
/// partialPlane() fits it, for those of them whose complete-window slope or
/// residual is NaN and whose centre is known. An unknown cell adds 0 to every
/// sum, which leaves a sum as it is (a sum that starts at +0 is never −0).
FOOTHOLD_VEC_INLINE void knownCellPlane(const double* zc, const DescriptorWorkspace& ws,
                                        double* slope, double* rms) noexcept {
  const int w = ws.params_.plane_half_width;
  const double res = ws.resolution_;
  const std::ptrdiff_t* offsets = ws.plane_offsets_.data();
  const Vec zero = broadcast(0.0), one = broadcast(1.0);
  const Vec c = load(zc);
  Vec n = zero, sx = zero, sy = zero, sxx = zero, sxy = zero, syy = zero;
  Vec sd = zero, sxd = zero, syd = zero, sdd = zero;
  int o = 0;
  for (int di = -w; di <= w; ++di) {
    for (int dj = -w; dj <= w; ++dj, ++o) {
      const double x = dj * res;
      const double y = di * res;
      const Vec z = load(zc + offsets[o]);
      const Vec d = z == z ? z - c : zero;
      n += z == z ? one : zero;
      sx += z == z ? broadcast(x) : zero;
      sy += z == z ? broadcast(y) : zero;
      sxx += z == z ? broadcast(x * x) : zero;
      sxy += z == z ? broadcast(x * y) : zero;
      syy += z == z ? broadcast(y * y) : zero;
      sd += d;
      sxd += x * d;
      syd += y * d;
      sdd += d * d;
    }
  }
  const Vec mx = sx / n, my = sy / n, md = sd / n;
  const Vec cxx = sxx - sx * mx, cyy = syy - sy * my, cxy = sxy - sx * my;
  const Vec cxd = sxd - sx * md, cyd = syd - sy * md, cdd = sdd - sd * md;
  const Vec det = cxx * cyy - cxy * cxy;
  const Vec gx = (cyy * cxd - cxy * cyd) / det;
  const Vec gy = (cxx * cyd - cxy * cxd) / det;
  const Vec ss = cdd - gx * cxd - gy * cyd;
  const Vec clamped = ss < zero ? zero : ss;
  const Vec g2 = gx * gx + gy * gy;
  const Vec det_floor = 1e-9 * cxx * cyy;
  const double cells = static_cast<double>((2 * w + 1) * (2 * w + 1));
  for (int l = 0; l < kLanes; ++l) {
    if (std::isnan(zc[l]) || !(std::isnan(slope[l]) || std::isnan(rms[l]))) continue;
    // The tests of partialPlane(): more than half of the window known, and
    // the known cells not on one line.
    const bool fit = 2.0 * n[l] >= cells && det[l] > det_floor[l];
    slope[l] = fit ? arctanNonNegative(std::sqrt(g2[l])) : kNaN;
    rms[l] = fit ? std::sqrt(clamped[l] / n[l]) : kNaN;
  }
}

FOOTHOLD_DESCRIPTOR_CLONES
void planeRow(const RowContext& row, const DescriptorWorkspace& ws, double second_moment) {
  constexpr int kPlaneVecs = kVecs8;
  const int w = ws.params_.plane_half_width;
  const double res = ws.resolution_;
  const double cells = static_cast<double>((2 * w + 1) * (2 * w + 1));
  const std::ptrdiff_t* offsets = ws.plane_offsets_.data();
  for (int q = 0; q < row.chunks * (kVecs8 / kPlaneVecs); ++q) {
    const double* zc = row.zc + q * kPlaneVecs * kLanes8;
    Vec8 c[kPlaneVecs], sz[kPlaneVecs], sx[kPlaneVecs], sy[kPlaneVecs], s2[kPlaneVecs];
    for (int v = 0; v < kPlaneVecs; ++v) {
      c[v] = load8(zc + v * kLanes8);
      sz[v] = broadcast8(0.0);
      sx[v] = sz[v];
      sy[v] = sz[v];
      s2[v] = sz[v];
    }
    int o = 0;
    for (int di = -w; di <= w; ++di) {
      for (int dj = -w; dj <= w; ++dj, ++o) {
        const Vec8 x = broadcast8(dj * res);
        const Vec8 y = broadcast8(di * res);
        const double* zn = zc + offsets[o];
        for (int v = 0; v < kPlaneVecs; ++v) {
          const Vec8 d = load8(zn + v * kLanes8) - c[v];
          sz[v] += d;
          sx[v] += x * d;
          sy[v] += y * d;
          s2[v] += d * d;
        }
      }
    }
    double* slope = row.out + idx(Descriptor::kSlope) * row.cols + q * kPlaneVecs * kLanes8;
    double* rms = row.out + idx(Descriptor::kPlaneRms) * row.cols + q * kPlaneVecs * kLanes8;
    const Vec8 m = broadcast8(second_moment);
    const Vec8 n = broadcast8(cells);
    const Vec8 zero = broadcast8(0.0);
    for (int v = 0; v < kPlaneVecs; ++v) {
      const Vec8 gx = sx[v] / m;
      const Vec8 gy = sy[v] / m;
      const Vec8 mean = sz[v] / n;
      const Vec8 ss = s2[v] - mean * sz[v] - gx * sx[v] - gy * sy[v];
      const Vec8 clamped = ss < zero ? zero : ss;  // NaN passes through
      const Vec8 g2 = gx * gx + gy * gy;
      const Vec8 mean_square = clamped / n;
      Vec8 root_mean_square, gradient;
      double lanes = 0.0;  // NaN when a lane's window is incomplete
      for (int l = 0; l < kLanes8; ++l) {
        root_mean_square[l] = std::sqrt(mean_square[l]);
        gradient[l] = std::sqrt(g2[l]);
        lanes += sz[v][l] * 0.0;
      }
      store(rms + v * kLanes8, root_mean_square);
      store(slope + v * kLanes8, arctanNonNegative(gradient));
      const bool incomplete = std::isnan(lanes);
      if (incomplete) {
        for (int h = 0; h < kLanes8; h += kLanes)
          knownCellPlane(zc + v * kLanes8 + h, ws, slope + v * kLanes8 + h, rms + v * kLanes8 + h);
      }
    }
  }
}

// Drop, rise and the edge search in one pass over the offsets by distance.
// A cell has an edge within a disc exactly when its drop or rise there
// exceeds the threshold: rounding is monotone, so max fl(z − z_c) =
// fl(max z − z_c), and fl(z_c − z) = −fl(z − z_c). So the running minimum
// and maximum that give drop and rise also find the nearest edge: after
// each distance, a cell whose drop or rise first exceeds the threshold takes
// that distance. Whether every cell of the chunk has its edge is asked at the
// end of each range of distances (ws.range_end_), and the pass stops once
// all have and the largest disc is done.

/// The running minimum and maximum extended over offsets [o, end).
FOOTHOLD_VEC_INLINE void extendExtremes(const double* zc, const std::ptrdiff_t* offsets,
                                        std::size_t o, std::size_t end, Vec8* mn,
                                        Vec8* mx) noexcept {
  // NaN neighbours fail both comparisons and are skipped; a NaN centre stays NaN.
  for (; o < end; ++o) {
    const double* zn = zc + offsets[o];
    for (int v = 0; v < kVecs8; ++v) {
      const Vec8 x = load8(zn + v * kLanes8);
      mn[v] = x < mn[v] ? x : mn[v];
      mx[v] = x > mx[v] ? x : mx[v];
    }
  }
}

/// dist lowered to d in the cells whose extremes differ from the centre by
/// more than t. The first distance with an edge is the nearest: later ones
/// are farther, so the minimum keeps it. (The comparisons stay inside the
/// selects: GCC 12 does not vectorise a 64-byte mask held as a value.)
FOOTHOLD_VEC_INLINE void markEdges(const Vec8* c, const Vec8* mn, const Vec8* mx, Vec8 t, Vec8 d,
                                   Vec8 none, Vec8* dist) noexcept {
  for (int v = 0; v < kVecs8; ++v) {
    // The rise or the drop exceeds t exactly when the larger does.
    const Vec8 rise = mx[v] - c[v], drop = c[v] - mn[v];
    const Vec8 larger = rise > drop ? rise : drop;
    const Vec8 candidate = larger > t ? d : none;
    dist[v] = candidate < dist[v] ? candidate : dist[v];
  }
}

FOOTHOLD_VEC_INLINE void storeDropRise(const RowContext& row, int q, std::size_t disc,
                                       const Vec8* c, const Vec8* mn, const Vec8* mx) noexcept {
  double* drop = row.out + (idx(Descriptor::kDropFoot) + 2 * disc) * row.cols + q * kChunk;
  double* rise = drop + row.cols;
  for (int v = 0; v < kVecs8; ++v) {
    store(drop + v * kLanes8, c[v] - mn[v]);
    store(rise + v * kLanes8, mx[v] - c[v]);
  }
}

FOOTHOLD_DESCRIPTOR_CLONES
void discsAndEdgeRow(const RowContext& row, const DescriptorWorkspace& ws) {
  const std::ptrdiff_t* offsets = ws.reach_offsets_.data();
  const std::size_t levels = ws.level_end_.size();
  const std::size_t edge_levels = ws.edge_levels_;
  const Vec8 t = broadcast8(ws.params_.edge_threshold);
  const Vec8 none = broadcast8(ws.params_.edge_max_distance);
  const Vec8 unknown = broadcast8(-1.0);
  for (int q = 0; q < row.chunks; ++q) {
    const double* zc = row.zc + q * kChunk;
    Vec8 c[kVecs8], mn[kVecs8], mx[kVecs8], dist[kVecs8];
    for (int v = 0; v < kVecs8; ++v) {
      c[v] = load8(zc + v * kLanes8);
      mn[v] = c[v];
      mx[v] = c[v];
      // An unknown centre searches nothing (its result is NaN whatever dist is).
      dist[v] = c[v] == c[v] ? none : unknown;
    }
    bool searching = edge_levels > 0 && largestLane(dist) > 0.0;
    std::size_t disc = 0;
    for (; disc < 3 && ws.disc_levels_[disc] == 0; ++disc)
      storeDropRise(row, q, disc, c, mn, mx);
    std::size_t o = 0, r = 0;
    for (std::size_t level = 0; level < levels && (searching || disc < 3); ++level) {
      const std::size_t o_end = ws.level_end_[level];
      extendExtremes(zc, offsets, o, o_end, mn, mx);
      o = o_end;
      if (searching) markEdges(c, mn, mx, t, broadcast8(ws.level_distance_[level]), none, dist);
      if (level + 1 < ws.range_end_[r]) continue;
      ++r;
      // Whether a cell still has no edge is asked only at the end of a
      // range: the answer is a reduction over the chunk, dearer than marking
      // a few more distances (the rough 400 × 400 map measured 8.1 ms with a
      // test after every distance, 7.6 ms with one every four, 7.7 ms every
      // eight).
      searching =
          searching && level + 1 < edge_levels && largestLane(dist) > ws.level_distance_[level];
      for (; disc < 3 && ws.disc_levels_[disc] == level + 1; ++disc)
        storeDropRise(row, q, disc, c, mn, mx);
    }
    double* out = row.out + idx(Descriptor::kEdgeDistance) * row.cols + q * kChunk;
    for (int v = 0; v < kVecs8; ++v) {
      store(out + v * kLanes8, dist[v] + (c[v] - c[v]));  // NaN when the centre is unknown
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
  // The foot disc is the smallest of the three nested discs.
  check(std::isfinite(foot_radius) && foot_radius > 0.0 && foot_radius <= kMidRadius,
        "foot_radius must be in (0, 0.015] m", foot_radius);
  check(plane_half_width >= 1 && plane_half_width <= 10, "plane_half_width must be in [1, 10]",
        plane_half_width);
  check(std::isfinite(edge_threshold) && edge_threshold > 0.0 && edge_threshold <= 1.0,
        "edge_threshold must be in (0, 1] m", edge_threshold);
  check(std::isfinite(edge_max_distance) && edge_max_distance > 0.0 && edge_max_distance <= 0.2,
        "edge_max_distance must be in (0, 0.2] m", edge_max_distance);
}

DescriptorVector computeDescriptors(const HeightGrid& map, const CertaintyGrid* certainty,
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
  std::size_t k = 0;
  for (int level = 0; level < 3; ++level) {
    for (; k < static_cast<std::size_t>(kLevelEnd[level]); ++k) {
      const double d = zc - heightOrNaN(map, i + kSumOffsets[k].di, j + kSumOffsets[k].dj);
      s += d;
      a += std::fabs(d);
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
    double sz = 0.0, sx = 0.0, sy = 0.0, s2 = 0.0;
    for (int di = -w; di <= w; ++di) {
      for (int dj = -w; dj <= w; ++dj) {
        const double x = dj * res;
        const double y = di * res;
        const double d = heightOrNaN(map, i + di, j + dj) - zc;
        sz += d;
        sx += x * d;
        sy += y * d;
        s2 += d * d;
      }
    }
    const double gx = sx / second_moment;
    const double gy = sy / second_moment;
    const double mean = sz / cells;
    // Σ e² = Σ d² − (the part the plane explains), by the normal equations.
    const double ss = s2 - mean * sz - gx * sx - gy * sy;
    out[idx(Descriptor::kPlaneRms)] = std::sqrt((ss < 0.0 ? 0.0 : ss) / cells);
    out[idx(Descriptor::kSlope)] = arctanNonNegative(std::sqrt(gx * gx + gy * gy));
  }
  completeFromKnownCells([&](int di, int dj) { return heightOrNaN(map, i + di, j + dj); }, zc,
                         params.plane_half_width, res, out.data(), 1);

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

void computeDescriptorBlock(const HeightGrid& map, const CertaintyGrid* certainty, CellIndex first,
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
  const int chunks = (cols + kChunk - 1) / kChunk;
  const int padded_cols = chunks * kChunk;
  const int width = padded_cols + 2 * pad;
  const std::size_t padded_cells =
      static_cast<std::size_t>(rows + 2 * pad) * static_cast<std::size_t>(width);
  if (ws.padded_.size() < padded_cells) ws.padded_.resize(padded_cells);
  const std::size_t row_cells = kCount * static_cast<std::size_t>(padded_cols);
  if (ws.row_out_.size() < row_cells) ws.row_out_.resize(row_cells);
  out.first = first;
  out.rows = rows;
  out.cols = cols;
  if (out.values.size() != kCount * out.cellCount()) out.values.resize(kCount * out.cellCount());
  setStride(ws, width);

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

  const double second_moment = planeSecondMoment(ws.params_.plane_half_width, res);
  const std::size_t cells = out.cellCount();
  for (int r = 0; r < rows; ++r) {
    RowContext row;
    row.zc = ws.padded_.data() + static_cast<std::size_t>(r + pad) * width + pad;
    row.chunks = chunks;
    // A row is written in place when its chunks, which may reach past the
    // block's columns into the next rows' cells (overwritten when those rows
    // are computed, in order), stay inside each descriptor's values; the
    // last rows of a block of part chunks go through the row buffer.
    const bool in_place = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                              static_cast<std::size_t>(padded_cols) <=
                          cells;
    row.out =
        in_place ? out.values.data() + static_cast<std::size_t>(r) * cols : ws.row_out_.data();
    row.cols = in_place ? cells : static_cast<std::size_t>(padded_cols);
    windowSumsRow(row, ws);
    discsAndEdgeRow(row, ws);
    planeRow(row, ws, second_moment);

    // Certainty; and every descriptor NaN for cells off the map, the block's
    // columns [on_begin, on_end) of a row on it.
    const int i = first.row + r;
    const bool row_on_map = i >= 0 && i < g.rows;
    const int on_begin = row_on_map ? std::clamp(-first.col, 0, cols) : cols;
    const int on_end = row_on_map ? std::clamp(g.cols - first.col, on_begin, cols) : cols;
    double* cert = row.out + idx(Descriptor::kCertainty) * row.cols;
    for (int c = on_begin; c < on_end; ++c)
      cert[c] = certaintyAt(certainty, i, first.col + c);
    for (std::size_t d = 0; d < kCount && (on_begin > 0 || on_end < cols); ++d) {
      std::fill(row.out + d * row.cols, row.out + d * row.cols + on_begin, kNaN);
      std::fill(row.out + d * row.cols + on_end, row.out + d * row.cols + cols, kNaN);
    }
    if (in_place) continue;
    for (std::size_t d = 0; d < kCount; ++d) {
      std::copy_n(row.out + d * row.cols, cols,
                  out.values.data() + d * cells + static_cast<std::size_t>(r) * cols);
    }
  }
}

void computeDescriptorMap(const HeightGrid& map, const CertaintyGrid* certainty,
                          const TerrainDescriptorParams& params, DescriptorWorkspace& workspace,
                          DescriptorBlock& out) {
  if (map.empty()) throw InputError("terrain descriptors: the map is empty");
  computeDescriptorBlock(map, certainty, {0, 0}, map.rows(), map.cols(), params, workspace, out);
}

}  // namespace foothold
