#include "foothold/features/terrain_coefficients.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "arccos.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The per-cell loops are compiled for the baseline ISA, AVX2 and AVX-512;
// the loader picks the best one the CPU has (GCC/Clang function
// multiversioning on x86-64 ELF). The arithmetic is the same IEEE operations
// in the same order in every clone (the module is built with
// -ffp-contract=off, so no FMA), so the results do not depend on the machine.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define FOOTHOLD_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FOOTHOLD_VECTOR_CLONES
#endif

// The 8-neighbour ring, counter-clockwise seen from above (z up), starting
// east (+x): E, NE, N, NW, W, SW, S, SE. Rows run along +y, columns along +x,
// so "north" is row + 1. Ring neighbour k lies at angle k·45° from +x.
constexpr std::array<int, 8> kRingRow = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr std::array<int, 8> kRingCol = {1, 1, 0, -1, -1, -1, 0, 1};

// f counts as vertical when its horizontal part is this small relative to
// |f|: below it the "direction" of f_xy is rounding noise (e.g. from rotating
// (0, 0, −1) through a body pose), and the 8-neighbour normal is used.
constexpr double kVerticalRelativeTolerance = 1e-9;

// Largest |cell index| the window centre is given: far enough off any map
// (kMaxGridCells) that every cell is NaN, small enough that first + size
// cannot overflow an int.
constexpr double kMaxCentreIndex = 1 << 29;

// K3 depends on f only through the choice of ring neighbours and f's unit
// vector; the surface normal n = Σ s_i × s_{i+1} is linear in the height
// differences d_k = z_c − z_k, with a constant vertical part. This stencil
// holds that linear map, so per cell K3 costs two 8-term dot products, a
// square root and an arccos.
struct NormalStencil {
  // NaN when f is undefined, so K3 comes out NaN without a branch.
  Eigen::Vector3d f_unit = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  int first = 0;               // ring index of s1
  int count = 0;               // 5 (chain s1..s5) or 8 (closed ring)
  std::array<double, 8> cx{};  // n_x = Σ_k cx[k]·d_k
  std::array<double, 8> cy{};  // n_y = Σ_k cy[k]·d_k
  double nz = 0.0;             // n_z [m²], > 0
};

/// Index of the ring neighbour nearest by angle to the horizontal direction
/// (fx, fy). A direction exactly halfway would need tan 22.5° (irrational)
/// as a ratio, which no pair of doubles has; when rounding makes the computed
/// angle land on a halfway line, floor(· + 0.5) picks the counter-clockwise
/// neighbour.
int nearestRingNeighbour(double fx, double fy) noexcept {
  const double sector = std::atan2(fy, fx) / (std::numbers::pi / 4.0);  // in [−4, 4]
  const int k = static_cast<int>(std::floor(sector + 0.5));
  return ((k % 8) + 8) % 8;
}

NormalStencil makeNormalStencil(const Eigen::Vector3d& f, double resolution) noexcept {
  NormalStencil stencil;
  if (!f.allFinite()) return stencil;
  const double scale = f.cwiseAbs().maxCoeff();
  if (scale == 0.0) return stencil;
  // Scaling first keeps |f| from overflowing for huge inputs.
  const Eigen::Vector3d f_scaled = f / scale;
  stencil.f_unit = f_scaled / f_scaled.norm();

  // No overflow or harmful underflow: the largest component of f_scaled is ±1.
  const double horizontal = std::sqrt(f_scaled.x() * f_scaled.x() + f_scaled.y() * f_scaled.y());
  if (horizontal <= kVerticalRelativeTolerance * f_scaled.norm()) {
    stencil.first = 0;
    stencil.count = 8;
  } else {
    stencil.first = (nearestRingNeighbour(f_scaled.x(), f_scaled.y()) + 6) % 8;  // centre − 2
    stencil.count = 5;
  }

  // s_k = (ax_k, ay_k, h_k) with h_k = −d_k. For each consecutive pair (p, q):
  // s_p × s_q = (ay_p h_q − h_p ay_q, h_p ax_q − ax_p h_q, ax_p ay_q − ay_p ax_q).
  const int pairs = stencil.count == 8 ? 8 : 4;
  for (int i = 0; i < pairs; ++i) {
    const int p = (stencil.first + i) % 8;
    const int q = (stencil.first + i + 1) % 8;
    const double ax_p = kRingCol[p] * resolution, ay_p = kRingRow[p] * resolution;
    const double ax_q = kRingCol[q] * resolution, ay_q = kRingRow[q] * resolution;
    stencil.cx[q] -= ay_p;
    stencil.cx[p] += ay_q;
    stencil.cy[p] -= ax_q;
    stencil.cy[q] += ax_p;
    stencil.nz += ax_p * ay_q - ay_p * ax_q;
  }
  return stencil;
}

/// arccos(n·f̂ / |n|), clamped so rounding cannot push the cosine past ±1.
/// NaN when f is undefined (f_unit is NaN then) or n has a NaN.
inline double angleToNormal(double nx, double ny, const NormalStencil& s) noexcept {
  const double dot = nx * s.f_unit.x() + ny * s.f_unit.y() + s.nz * s.f_unit.z();
  const double norm = std::sqrt(nx * nx + ny * ny + s.nz * s.nz);
  const double cosine = dot / norm;
  // Written so that NaN passes through (both comparisons false).
  const double clamped = cosine < -1.0 ? -1.0 : (cosine > 1.0 ? 1.0 : cosine);
  return features_detail::arccos(clamped);
}

/// Height of (row, col), NaN when off the map.
inline double heightOrNaN(const HeightGrid& map, int row, int col) noexcept {
  return map.geometry().contains({row, col}) ? map(row, col) : kNaN;
}

/// Differences d_k = z_c − z_k to the ring neighbours; NaN where a neighbour
/// is unknown or off the map. Returns z_c (NaN when unknown).
inline double ringDifferences(const HeightGrid& map, CellIndex cell,
                              std::array<double, 8>& d) noexcept {
  const double zc = heightOrNaN(map, cell.row, cell.col);
  for (int k = 0; k < 8; ++k) {
    d[k] = zc - heightOrNaN(map, cell.row + kRingRow[k], cell.col + kRingCol[k]);
  }
  return zc;
}

/// K3 from ring differences, using only the neighbours the stencil needs (an
/// unknown neighbour behind the foot does not spoil it).
inline double k3FromDifferences(const std::array<double, 8>& d, const NormalStencil& s) noexcept {
  double nx = 0.0, ny = 0.0;
  for (int i = 0; i < s.count; ++i) {
    const int k = (s.first + i) % 8;
    nx += s.cx[k] * d[k];
    ny += s.cy[k] * d[k];
  }
  return angleToNormal(nx, ny, s);  // NaN propagates from any NaN d used
}

struct CellResult {
  double z, k1, k2, k3;
};

/// Any cell, with bounds checks: the path for border cells and cells next to
/// unknown heights.
CellResult checkedCell(const HeightGrid& map, CellIndex cell, const NormalStencil& s) noexcept {
  if (!map.geometry().contains(cell)) return {kNaN, kNaN, kNaN, kNaN};
  std::array<double, 8> d;
  CellResult result;
  result.z = ringDifferences(map, cell, d);
  result.k1 = 0.0;
  result.k2 = 0.0;
  for (int k = 0; k < 8; ++k) {
    result.k1 += d[k];
    result.k2 += std::abs(d[k]);
  }
  result.k3 = k3FromDifferences(d, s);
  return result;
}

/// K1, K2, K3 of `count` consecutive cells of one map row whose 3 × 3 blocks
/// lie inside the map. `south`, `mid`, `north` point at the first cell's
/// column in rows row − 1, row, row + 1 (so [-1] and [count] are valid).
/// Branch-free, so the compiler vectorises it: all 8 differences enter K3
/// with the stencil's (possibly zero) weights, which makes K3 NaN whenever
/// any height of the block is NaN. The caller repairs those cells where the
/// 5-neighbour normal may not need the NaN (fixUpK3). (A "run has a NaN"
/// flag returned from here would save that scan, but GCC 12 then stops
/// vectorising the SSE2 version.) The restrict pointers are sound because the outputs never overlap
/// the map (checked at the public entry points).
FOOTHOLD_VECTOR_CLONES
void interiorRun(const double* __restrict south, const double* __restrict mid,
                 const double* __restrict north, int count, const NormalStencil& stencil,
                 double* __restrict k1, double* __restrict k2, double* __restrict k3) noexcept {
  const std::array<double, 8> cx = stencil.cx;
  const std::array<double, 8> cy = stencil.cy;
  const double nz = stencil.nz;
  const double fx = stencil.f_unit.x(), fy = stencil.f_unit.y(), fz = stencil.f_unit.z();
  const double nz_fz = nz * fz, nz_nz = nz * nz;
  for (int i = 0; i < count; ++i) {
    const double zc = mid[i];
    // Ring order E, NE, N, NW, W, SW, S, SE.
    const double d0 = zc - mid[i + 1];
    const double d1 = zc - north[i + 1];
    const double d2 = zc - north[i];
    const double d3 = zc - north[i - 1];
    const double d4 = zc - mid[i - 1];
    const double d5 = zc - south[i - 1];
    const double d6 = zc - south[i];
    const double d7 = zc - south[i + 1];
    k1[i] = ((d0 + d1) + (d2 + d3)) + ((d4 + d5) + (d6 + d7));
    k2[i] = ((std::abs(d0) + std::abs(d1)) + (std::abs(d2) + std::abs(d3))) +
            ((std::abs(d4) + std::abs(d5)) + (std::abs(d6) + std::abs(d7)));
    const double nx = ((cx[0] * d0 + cx[1] * d1) + (cx[2] * d2 + cx[3] * d3)) +
                      ((cx[4] * d4 + cx[5] * d5) + (cx[6] * d6 + cx[7] * d7));
    const double ny = ((cy[0] * d0 + cy[1] * d1) + (cy[2] * d2 + cy[3] * d3)) +
                      ((cy[4] * d4 + cy[5] * d5) + (cy[6] * d6 + cy[7] * d7));
    const double cosine = (nx * fx + ny * fy + nz_fz) / std::sqrt(nx * nx + ny * ny + nz_nz);
    // Rounding may push |cosine| a hair past 1; NaN passes through.
    const double clamped = cosine < -1.0 ? -1.0 : (cosine > 1.0 ? 1.0 : cosine);
    k3[i] = features_detail::arccos(clamped);
  }
}

/// Recomputes K3 of the cells of a run whose 3 × 3 block had a NaN (K1 is
/// NaN) when the 5-neighbour normal may not use that NaN.
void fixUpK3(const HeightGrid& map, int row, int first_col, int count, const NormalStencil& s,
             const double* k1, double* k3) noexcept {
  if (s.count != 5) return;  // the 8-neighbour normal uses every height
  for (int i = 0; i < count; ++i) {
    if (std::isnan(k1[i])) k3[i] = checkedCell(map, {row, first_col + i}, s).k3;
  }
}

/// K4 of `count` consecutive cells of row `row` starting at column `first_col`.
FOOTHOLD_VECTOR_CLONES
void distanceRun(const GridGeometry& g, int row, int first_col, int count,
                 const Eigen::Vector2d& nominal_xy, double* __restrict k4) noexcept {
  const double dy = (g.origin.y() + row * g.resolution) - nominal_xy.y();
  const double ox = g.origin.x(), res = g.resolution, x0 = nominal_xy.x();
  for (int i = 0; i < count; ++i) {
    const double dx = (ox + (first_col + i) * res) - x0;  // as cellCentre computes it
    k4[i] = std::sqrt(dx * dx + dy * dy);
  }
}

inline bool isInterior(const GridGeometry& g, CellIndex c) noexcept {
  return c.row >= 1 && c.row <= g.rows - 2 && c.col >= 1 && c.col <= g.cols - 2;
}

/// One cell through the same arithmetic as the window and map paths, so the
/// single-cell functions agree with them exactly.
CellResult anyCell(const HeightGrid& map, CellIndex cell, const NormalStencil& s) noexcept {
  if (!isInterior(map.geometry(), cell)) return checkedCell(map, cell, s);
  CellResult result;
  result.z = map(cell);
  interiorRun(&map(cell.row - 1, cell.col), &map(cell.row, cell.col), &map(cell.row + 1, cell.col),
              1, s, &result.k1, &result.k2, &result.k3);
  fixUpK3(map, cell.row, cell.col, 1, s, &result.k1, &result.k3);
  return result;
}

// Windows up to this size whose cells are all interior take the one-run path
// (its scratch lives on the stack: ≤ 16 KB).
constexpr int kMaxBlockWindow = 21;

/// A window of interior cells, size ≤ kMaxBlockWindow: the (size + 2)² heights
/// it needs are copied into one contiguous block, so the whole window is a
/// single long interiorRun (short runs of 15 would spend most of their time
/// in the scalar loop tail). The run also visits the block's padding columns;
/// their results are garbage and are not copied out.
void windowAsOneRun(const HeightGrid& map, const NormalStencil& stencil, FeatureWindow& window) {
  constexpr int kMaxStride = kMaxBlockWindow + 2;
  constexpr int kMaxRun = (kMaxBlockWindow - 1) * kMaxStride + kMaxBlockWindow;
  std::array<double, kMaxStride * kMaxStride> block;
  std::array<double, kMaxRun> k1, k2, k3;
  const int size = window.size;
  const int stride = size + 2;
  for (int r = 0; r < stride; ++r) {
    const double* source = &map(window.first.row - 1 + r, window.first.col - 1);
    std::copy(source, source + stride, block.data() + static_cast<std::ptrdiff_t>(r) * stride);
  }
  // Block cell (1, 1) is window cell (0, 0); the run ends at block cell (size, size).
  const int run = (size - 1) * stride + size;
  interiorRun(block.data() + 1, block.data() + stride + 1, block.data() + 2 * stride + 1, run,
              stencil, k1.data(), k2.data(), k3.data());
  for (int r = 0; r < size; ++r) {
    const std::size_t out = static_cast<std::size_t>(r) * static_cast<std::size_t>(size);
    const std::ptrdiff_t in = static_cast<std::ptrdiff_t>(r) * stride;
    const double* z = block.data() + in + stride + 1;
    std::copy(z, z + size, window.z.data() + out);
    std::copy(k1.data() + in, k1.data() + in + size, window.k1.data() + out);
    std::copy(k2.data() + in, k2.data() + in + size, window.k2.data() + out);
    std::copy(k3.data() + in, k3.data() + in + size, window.k3.data() + out);
    fixUpK3(map, window.first.row + r, window.first.col, size, stencil, window.k1.data() + out,
            window.k3.data() + out);
  }
}

/// Any window, row by row: interior stretches as runs, the rest (border cells,
/// cells off the map) through the checked path. K4 is left to windowDistances.
void windowByRows(const HeightGrid& map, const NormalStencil& stencil, FeatureWindow& window) {
  const GridGeometry& g = map.geometry();
  const int size = window.size;
  for (int r = 0; r < size; ++r) {
    const int row = window.first.row + r;
    const std::size_t offset = static_cast<std::size_t>(r) * static_cast<std::size_t>(size);
    double* z = window.z.data() + offset;
    double* k1 = window.k1.data() + offset;
    double* k2 = window.k2.data() + offset;
    double* k3 = window.k3.data() + offset;

    // Window columns [begin, end) are interior map cells.
    int begin = size, end = size;
    if (row >= 1 && row <= g.rows - 2) {
      begin = std::clamp(1 - window.first.col, 0, size);
      end = std::clamp(g.cols - 1 - window.first.col, begin, size);
    }
    auto storeChecked = [&](int c) {
      const CellResult result = checkedCell(map, {row, window.first.col + c}, stencil);
      z[c] = result.z;
      k1[c] = result.k1;
      k2[c] = result.k2;
      k3[c] = result.k3;
    };
    for (int c = 0; c < begin; ++c)
      storeChecked(c);
    if (begin < end) {
      const int col = window.first.col + begin;
      const int count = end - begin;
      const double* mid = &map(row, col);
      std::copy(mid, mid + count, z + begin);
      interiorRun(&map(row - 1, col), mid, &map(row + 1, col), count, stencil, k1 + begin,
                  k2 + begin, k3 + begin);
      fixUpK3(map, row, col, count, stencil, k1 + begin, k3 + begin);
    }
    for (int c = end; c < size; ++c)
      storeChecked(c);
  }
}

FOOTHOLD_VECTOR_CLONES
void sqrtInPlace(double* __restrict values, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i)
    values[i] = std::sqrt(values[i]);
}

/// K4 of the window (NaN off the map): squared distances row by row, then one
/// vectorised square root over the whole window. Same operations as
/// distanceRun, so the same bits as coefficientK4.
void windowDistances(const GridGeometry& g, const Eigen::Vector2d& nominal_xy,
                     FeatureWindow& window) noexcept {
  const int size = window.size;
  const double ox = g.origin.x(), res = g.resolution, x0 = nominal_xy.x();
  for (int r = 0; r < size; ++r) {
    const int row = window.first.row + r;
    double* k4 = window.k4.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(size);
    const double dy = (g.origin.y() + row * res) - nominal_xy.y();
    // Every cell first, in a loop without a test the compiler vectorises;
    // then NaN for the cells off the map.
    for (int c = 0; c < size; ++c) {
      const double dx = (ox + (window.first.col + c) * res) - x0;
      k4[c] = dx * dx + dy * dy;
    }
    const bool row_on_map = row >= 0 && row < g.rows;
    const int on_begin = row_on_map ? std::clamp(-window.first.col, 0, size) : size;
    const int on_end = row_on_map ? std::clamp(g.cols - window.first.col, on_begin, size) : size;
    std::fill(k4, k4 + on_begin, kNaN);
    std::fill(k4 + on_end, k4 + size, kNaN);
  }
  sqrtInPlace(window.k4.data(), window.k4.size());
}

}  // namespace

double coefficientK1(const HeightGrid& map, CellIndex cell) noexcept {
  return anyCell(map, cell, NormalStencil{}).k1;
}

double coefficientK2(const HeightGrid& map, CellIndex cell) noexcept {
  return anyCell(map, cell, NormalStencil{}).k2;
}

double coefficientK3(const HeightGrid& map, CellIndex cell,
                     const Eigen::Vector3d& foot_direction) noexcept {
  return anyCell(map, cell, makeNormalStencil(foot_direction, map.resolution())).k3;
}

double coefficientK4(const GridGeometry& geometry, CellIndex cell,
                     const Eigen::Vector2d& nominal_xy) noexcept {
  if (!geometry.contains(cell)) return kNaN;
  double k4 = kNaN;
  distanceRun(geometry, cell.row, cell.col, 1, nominal_xy, &k4);
  return k4;
}

TerrainCoefficients computeCoefficients(const HeightGrid& map, CellIndex cell,
                                        const Eigen::Vector3d& foot_direction,
                                        const Eigen::Vector2d& nominal_xy) noexcept {
  const CellResult r = anyCell(map, cell, makeNormalStencil(foot_direction, map.resolution()));
  return {r.k1, r.k2, r.k3, coefficientK4(map.geometry(), cell, nominal_xy)};
}

void FeatureWindow::resize(int cells_per_side) {
  constexpr int kMaxSide = 8191;  // keeps size² within kMaxGridCells
  if (cells_per_side < 1 || cells_per_side % 2 == 0 || cells_per_side > kMaxSide) {
    throw InputError("feature window size must be an odd number of cells between 1 and " +
                     std::to_string(kMaxSide) + ", got " + std::to_string(cells_per_side));
  }
  size = cells_per_side;
  const auto n =
      static_cast<std::size_t>(cells_per_side) * static_cast<std::size_t>(cells_per_side);
  for (std::vector<double>* buffer : {&z, &k1, &k2, &k3, &k4})
    buffer->assign(n, kNaN);
}

void computeWindowCoefficients(const HeightGrid& map, const Eigen::Vector2d& nominal_xy,
                               const Eigen::Vector3d& foot_direction, FeatureWindow& window) {
  const auto n = static_cast<std::size_t>(std::max(window.size, 0)) *
                 static_cast<std::size_t>(std::max(window.size, 0));
  if (window.size < 1 || window.size % 2 == 0 || window.z.size() != n || window.k1.size() != n ||
      window.k2.size() != n || window.k3.size() != n || window.k4.size() != n) {
    throw InputError("feature window was not sized with FeatureWindow::resize (size " +
                     std::to_string(window.size) + ")");
  }
  if (map.empty()) throw InputError("cannot compute features on an empty map");
  if (!nominal_xy.allFinite()) throw InputError("nominal foothold must be finite");

  const GridGeometry& g = map.geometry();
  // The same rounding as cellContaining, without clamping onto the map.
  auto centreIndex = [](double offset, double resolution) {
    const double index = std::floor(offset / resolution + 0.5);
    return static_cast<int>(std::clamp(index, -kMaxCentreIndex, kMaxCentreIndex));
  };
  const int size = window.size;
  const int half = size / 2;
  window.first = {centreIndex(nominal_xy.y() - g.origin.y(), g.resolution) - half,
                  centreIndex(nominal_xy.x() - g.origin.x(), g.resolution) - half};

  const NormalStencil stencil = makeNormalStencil(foot_direction, g.resolution);
  const bool all_interior = window.first.row >= 1 && window.first.row + size <= g.rows - 1 &&
                            window.first.col >= 1 && window.first.col + size <= g.cols - 1;
  if (all_interior && size <= kMaxBlockWindow) {
    windowAsOneRun(map, stencil, window);
  } else {
    windowByRows(map, stencil, window);
  }
  windowDistances(g, nominal_xy, window);
}

void computeMapCoefficients(const HeightGrid& map, const Eigen::Vector3d& foot_direction,
                            const Eigen::Vector2d& nominal_xy, CoefficientMaps& out) {
  if (map.empty()) throw InputError("cannot compute features on an empty map");
  for (const HeightGrid* grid : {&out.k1, &out.k2, &out.k3, &out.k4}) {
    if (grid == &map) {
      throw InputError("computeMapCoefficients: the height map cannot also be an output grid");
    }
  }
  const GridGeometry& g = map.geometry();
  for (HeightGrid* grid : {&out.k1, &out.k2, &out.k3, &out.k4}) {
    if (grid->empty() || !grid->geometry().sameAs(g)) *grid = HeightGrid(g, kNaN);
  }
  const NormalStencil stencil = makeNormalStencil(foot_direction, g.resolution);

  const int rows = g.rows, cols = g.cols;
  for (int row = 0; row < rows; ++row) {
    double* k1 = &out.k1(row, 0);
    double* k2 = &out.k2(row, 0);
    double* k3 = &out.k3(row, 0);
    distanceRun(g, row, 0, cols, nominal_xy, &out.k4(row, 0));
    auto storeChecked = [&](int col) {
      const CellResult result = checkedCell(map, {row, col}, stencil);
      k1[col] = result.k1;
      k2[col] = result.k2;
      k3[col] = result.k3;
    };
    if (row == 0 || row == rows - 1 || cols < 3) {
      for (int col = 0; col < cols; ++col)
        storeChecked(col);
      continue;
    }
    storeChecked(0);
    interiorRun(&map(row - 1, 1), &map(row, 1), &map(row + 1, 1), cols - 2, stencil, k1 + 1, k2 + 1,
                k3 + 1);
    fixUpK3(map, row, 1, cols - 2, stencil, k1 + 1, k3 + 1);
    storeChecked(cols - 1);
  }
}

}  // namespace foothold
