#include "foothold/selection/baseline_planners.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"
#include "window_search.hpp"

namespace foothold {
namespace {

void checkWindow(int window) {
  if (window < 1 || window % 2 == 0) {
    throw InputError("window must be an odd number of cells >= 1, got " + std::to_string(window));
  }
}

void checkPositive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(std::string(name) + " must be finite and > 0, got " + std::to_string(value));
  }
}

// Unbiased draw from [0, bound) (bound > 0) by rejection, so that the result
// depends only on the generator's output, not on the standard library.
std::uint64_t boundedDraw(std::mt19937_64& rng, std::uint64_t bound) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  std::uint64_t x = rng();
  while (x >= limit)
    x = rng();
  return x % bound;
}

double heightAt(const HeightGrid& map, int row, int col) noexcept {
  const CellIndex c{row, col};
  return map.geometry().contains(c) ? map(c) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// ---- nominal --------------------------------------------------------------

NominalPlanner::NominalPlanner(int window) : window_(window) {
  checkWindow(window);
}

FootholdChoice NominalPlanner::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  detail::startSearch(query, window_, workspace);
  std::fill(workspace.exclusion.begin(), workspace.exclusion.end(), ExclusionReason::kNotNominal);
  const int centre = (window_ / 2) * window_ + window_ / 2;
  if (!query.map.geometry().contains(detail::windowCell(workspace, centre))) {
    workspace.exclusion[static_cast<std::size_t>(centre)] = ExclusionReason::kUnknown;
    return detail::makeChoice(query, workspace, -1);
  }
  workspace.exclusion[static_cast<std::size_t>(centre)] = ExclusionReason::kNone;
  return detail::makeChoice(query, workspace, centre);
}

// ---- random ---------------------------------------------------------------

void RandomPlannerParams::validate() const {
  checkWindow(window);
  certainty.validate();
}

RandomPlanner::RandomPlanner(const RandomPlannerParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  params_.validate();
}

FootholdChoice RandomPlanner::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  detail::startSearch(query, params_.window, workspace);
  const std::size_t n = workspace.exclusion.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(workspace.features.z[i])) workspace.exclusion[i] = ExclusionReason::kUnknown;
  }
  detail::applyCertainty(query, params_.certainty, workspace);
  detail::applyReachability(query, workspace);
  const auto acceptable = static_cast<std::uint64_t>(
      std::count(workspace.exclusion.begin(), workspace.exclusion.end(), ExclusionReason::kNone));
  if (acceptable == 0) return detail::makeChoice(query, workspace, -1);
  std::uint64_t pick = boundedDraw(rng_, acceptable);
  for (std::size_t i = 0; i < n; ++i) {
    if (workspace.exclusion[i] != ExclusionReason::kNone) continue;
    if (pick-- == 0) return detail::makeChoice(query, workspace, static_cast<int>(i));
  }
  return detail::makeChoice(query, workspace, -1);  // not reached
}

// ---- heuristic ------------------------------------------------------------

void HeuristicParams::validate() const {
  checkWindow(window);
  if (!std::isfinite(max_slope) || max_slope <= 0.0 || max_slope > 1.5707963267948966) {
    throw InputError("max_slope must be in (0, pi/2] rad, got " + std::to_string(max_slope));
  }
  checkPositive(edge_radius, "edge_radius");
  checkPositive(edge_height, "edge_height");
  checkPositive(hole_radius, "hole_radius");
  checkPositive(hole_depth, "hole_depth");
  certainty.validate();
}

HeuristicPlanner::HeuristicPlanner(const HeuristicParams& params) : params_(params) {
  params_.validate();
}

FootholdChoice HeuristicPlanner::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  detail::startSearch(query, params_.window, workspace);
  const HeightGrid& map = query.map;
  const double res = map.resolution();
  const FeatureWindow& f = workspace.features;
  const std::size_t n = workspace.exclusion.size();
  // Rings of cells within the radii, as offsets (at most a few hundred cells).
  const int edge_cells = static_cast<int>(std::floor(params_.edge_radius / res + 1e-9));
  const int hole_cells = static_cast<int>(std::floor(params_.hole_radius / res + 1e-9));
  const double edge_r2 = (params_.edge_radius / res) * (params_.edge_radius / res) + 1e-9;
  const double tan_max_slope = std::tan(params_.max_slope);

  for (std::size_t i = 0; i < n; ++i) {
    const CellIndex cell = detail::windowCell(workspace, static_cast<int>(i));
    workspace.q[i] = f.k4[i];
    const double zc = f.z[i];
    // The 3 × 3 neighbourhood must be known (as for K1, K2).
    bool known = !std::isnan(zc) && !std::isnan(f.k4[i]);
    for (int dr = -1; dr <= 1 && known; ++dr) {
      for (int dc = -1; dc <= 1 && known; ++dc) {
        known = !std::isnan(heightAt(map, cell.row + dr, cell.col + dc));
      }
    }
    if (!known) {
      workspace.exclusion[i] = ExclusionReason::kUnknown;
      workspace.q[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  detail::applyCertainty(query, params_.certainty, workspace);

  for (std::size_t i = 0; i < n; ++i) {
    ExclusionReason& reason = workspace.exclusion[i];
    if (reason != ExclusionReason::kNone) continue;
    const CellIndex cell = detail::windowCell(workspace, static_cast<int>(i));
    const double zc = f.z[i];

    // Hole: walled in along +x, −x, +y and −y within hole_radius.
    int walled_sides = 0;
    constexpr int kDirections[4][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}};
    for (const auto& d : kDirections) {
      for (int step = 1; step <= hole_cells; ++step) {
        const double z = heightAt(map, cell.row + d[0] * step, cell.col + d[1] * step);
        if (z > zc + params_.hole_depth) {
          ++walled_sides;
          break;
        }
      }
    }
    if (walled_sides == 4) {
      reason = ExclusionReason::kHole;
      continue;
    }

    // Slope of the least-squares plane through the 3 × 3 neighbourhood.
    double gx = 0.0;
    double gy = 0.0;
    for (int d = -1; d <= 1; ++d) {
      gx += map(cell.row + d, cell.col + 1) - map(cell.row + d, cell.col - 1);
      gy += map(cell.row + 1, cell.col + d) - map(cell.row - 1, cell.col + d);
    }
    gx /= 6.0 * res;
    gy /= 6.0 * res;
    if (std::hypot(gx, gy) > tan_max_slope) {
      reason = ExclusionReason::kSteepSlope;
      continue;
    }

    // Edges: a much lower (top edge) or higher (cliff base) cell within edge_radius.
    bool near_top_edge = false;
    bool near_cliff_base = false;
    for (int dr = -edge_cells; dr <= edge_cells; ++dr) {
      for (int dc = -edge_cells; dc <= edge_cells; ++dc) {
        if (dr * dr + dc * dc > edge_r2) continue;
        const double z = heightAt(map, cell.row + dr, cell.col + dc);
        near_top_edge = near_top_edge || z < zc - params_.edge_height;
        near_cliff_base = near_cliff_base || z > zc + params_.edge_height;
      }
    }
    if (near_top_edge) {
      reason = ExclusionReason::kNearTopEdge;
    } else if (near_cliff_base) {
      reason = ExclusionReason::kNearCliffBase;
    }
  }
  detail::applyReachability(query, workspace);
  return detail::makeChoice(query, workspace, detail::argminScore(workspace));
}

}  // namespace foothold
