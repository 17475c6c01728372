#include "foothold/selection/slip_model_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "foothold/core/error.hpp"
#include "window_search.hpp"

namespace foothold {
namespace {

constexpr std::array<std::string_view, 4> kCoefficientNames{"K1", "K2", "K3", "K4"};

// The source of kHeightAboveNominal (below every K's).
constexpr int kHeightSource = -1 - static_cast<int>(kCoefficientNames.size());

// Where input `name` comes from: descriptor d as d, K(k+1) as -1 - k.
int inputSource(const std::string& name) {
  requireSlipModelInput(name);
  if (name == kHeightAboveNominal) return kHeightSource;
  const auto& names = descriptorNames();
  for (std::size_t d = 0; d < names.size(); ++d) {
    if (names[d] == name) return static_cast<int>(d);
  }
  const auto k = std::find(kCoefficientNames.begin(), kCoefficientNames.end(), name);
  return -1 - static_cast<int>(k - kCoefficientNames.begin());
}

// The mean of the known heights of window rows r0..r1 and columns c0..c1
// (inclusive); NaN when none is known.
double meanKnownHeight(const FeatureWindow& f, int r0, int r1, int c0, int c1) {
  double sum = 0.0;
  int count = 0;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const double z = f.z[static_cast<std::size_t>(r * f.size + c)];
      if (std::isnan(z)) continue;
      sum += z;
      ++count;
    }
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

// The height the window's cells are measured from: the centre cell's (the
// cell of the nominal foothold), else the known mean of the 3 × 3 around it,
// else of the window.
double nominalHeight(const FeatureWindow& f) {
  const int m = f.size / 2;
  const double centre = f.z[static_cast<std::size_t>(m * f.size + m)];
  if (!std::isnan(centre)) return centre;
  const double near = meanKnownHeight(f, std::max(m - 1, 0), std::min(m + 1, f.size - 1),
                                      std::max(m - 1, 0), std::min(m + 1, f.size - 1));
  return std::isnan(near) ? meanKnownHeight(f, 0, f.size - 1, 0, f.size - 1) : near;
}

}  // namespace

void requireSlipModelInput(std::string_view name) {
  const auto& descriptors = descriptorNames();
  if (name == kHeightAboveNominal) return;
  if (std::find(kCoefficientNames.begin(), kCoefficientNames.end(), name) !=
          kCoefficientNames.end() ||
      std::find(descriptors.begin(), descriptors.end(), name) != descriptors.end()) {
    return;
  }
  std::string valid = "K1, K2, K3, K4";
  for (std::string_view d : descriptors)
    valid += ", " + std::string(d);
  valid += ", " + std::string(kHeightAboveNominal);
  throw InputError("model input '" + std::string(name) +
                   "' is neither a terrain descriptor nor K1..K4 nor " +
                   std::string(kHeightAboveNominal) + " (" + valid + ")");
}

SlipModelPlanner::SlipModelPlanner(std::shared_ptr<const SlipModel> model,
                                   const LearnedPlannerParams& params,
                                   const TerrainDescriptorParams& descriptors)
    : model_(std::move(model)), params_(params), descriptor_params_(descriptors) {
  if (!model_) throw InputError("slip model selector needs a model");
  params_.validate();
  descriptor_params_.validate();
  for (const std::string& name : model_->inputNames())
    input_sources_.push_back(inputSource(name));
  columns_.resize(input_sources_.size());
}

FootholdChoice SlipModelPlanner::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  detail::prepareSearch(query, params_.window, workspace);
  const FeatureWindow& f = workspace.features;
  const std::size_t n = workspace.q.size();
  computeDescriptorBlock(query.map, query.certainty, f.first, f.size, f.size, descriptor_params_,
                         descriptor_workspace_, descriptors_);
  const std::array<const std::vector<double>*, 4> coefficients{&f.k1, &f.k2, &f.k3, &f.k4};
  for (std::size_t i = 0; i < input_sources_.size(); ++i) {
    const int source = input_sources_[i];
    if (source == kHeightSource) {
      const double base = nominalHeight(f);
      height_above_nominal_.resize(n);
      for (std::size_t c = 0; c < n; ++c)
        height_above_nominal_[c] = f.z[c] - base;
      columns_[i] = height_above_nominal_;
      continue;
    }
    columns_[i] =
        source >= 0 ? descriptors_.column(static_cast<Descriptor>(source))
                    : std::span<const double>(*coefficients[static_cast<std::size_t>(-1 - source)]);
  }
  double* q = workspace.q.data();
  model_->predictColumns(columns_, std::span<double>(q, n));

  const detail::CertaintyTest certainty(query, params_.certainty);
  if (!certainty.active()) {
    // Every cell is inside a slip model's bounds.
    std::uint8_t* in_bounds = workspace.scratch.data();
    std::fill_n(in_bounds, n, std::uint8_t{1});
    return detail::chooseByLabels(query, workspace, params_.k, params_.q_max, in_bounds);
  }
  // The tests in the documented order, cell by cell; Q stays for every cell
  // whose inputs are known, even when a later test excludes it.
  ExclusionReason* reason = workspace.exclusion.data();
  for (std::size_t i = 0; i < n; ++i) {
    q[i] += params_.k * f.k4[i];
    if (std::isnan(q[i]) || std::isnan(f.z[i])) {
      reason[i] = ExclusionReason::kUnknown;
      q[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    reason[i] = certainty.active() ? certainty(detail::windowCell(workspace, static_cast<int>(i)))
                                   : ExclusionReason::kNone;
    if (reason[i] == ExclusionReason::kNone && q[i] > params_.q_max) {
      reason[i] = ExclusionReason::kQAboveMax;
    }
  }
  detail::applyReachability(query, workspace);
  return detail::makeChoice(query, workspace, detail::argminScore(workspace));
}

}  // namespace foothold
