// Learned foothold selection from terrain descriptors (docs/selection.md,
// "Descriptor models").
//
// The paper's selector (surface_planner.hpp) predicts slip from K1..K4 of
// the 3 × 3 cells around a candidate. This one predicts it with a SlipModel
// (learning/slip_model.hpp) over any of the terrain descriptors
// (features/terrain_descriptors.hpp: roughness at three scales, drops and
// rises near the foot, plane slope and residual, edge distance), K1..K4 and
// the cell's height above the nominal foothold's, so that it can see an edge
// or a gap a few centimetres away. The rest is
// the paper's rule: Q = P + k·K4 over the W × W window around the nominal
// foothold, the least Q among acceptable cells, and the same exclusions
// (unknown, low certainty, inferred, Q above q_max, unreachable). A model
// extrapolates rather than refusing, so nothing is excluded as outside its
// training bounds; its predictions are clamped to the slip it was trained on.
#pragma once

#include <array>
#include <memory>
#include <string_view>
#include <vector>

#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/surface_planner.hpp"

namespace foothold {

/// The input name of a cell's height above the nominal foothold's [m]: the
/// map height of the cell minus that of the cell holding the nominal
/// foothold (the window's centre). Where the centre is unknown, the mean
/// of the known cells of the 3 × 3 around it stands in, and then the mean of
/// the window's known cells. Unlike the descriptors it depends on where the
/// window is, as K4 does.
inline constexpr std::string_view kHeightAboveNominal = "height_above_nominal";

/// Checks that a slip model may take `name` as an input: a terrain
/// descriptor (descriptorNames()), one of K1..K4 or kHeightAboveNominal,
/// which SlipModelPlanner gives a model for every cell. InputError naming it and the valid names
/// otherwise. Training checks its inputs with this before collecting.
void requireSlipModelInput(std::string_view name);

/// The learned planner over a descriptor model.
class SlipModelPlanner final : public FootholdPlanner {
 public:
  /// Validates `params` and resolves the model's inputs: each must be a
  /// descriptor name (descriptorNames()), K1..K4 or kHeightAboveNominal;
  /// InputError naming the first that is none of them. The model is shared, never copied per call.
  SlipModelPlanner(std::shared_ptr<const SlipModel> model, const LearnedPlannerParams& params = {},
                   const TerrainDescriptorParams& descriptors = {});

  [[nodiscard]] std::string_view name() const noexcept override { return "learned"; }
  [[nodiscard]] int windowSize() const noexcept override { return params_.window; }
  FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) override;

  [[nodiscard]] const LearnedPlannerParams& params() const noexcept { return params_; }
  [[nodiscard]] const SlipModel& model() const noexcept { return *model_; }

 private:
  // Where input i of the model comes from: a descriptor column, a
  // coefficient of the feature window (source = -1 - k for K(k+1)), or the
  // height above the nominal foothold (kHeightSource).
  std::vector<int> input_sources_;
  std::shared_ptr<const SlipModel> model_;
  LearnedPlannerParams params_;
  TerrainDescriptorParams descriptor_params_;
  // Per-search buffers (the planner is used by one controller at a time,
  // like the random planner's generator): reused, so a search allocates
  // nothing after the first.
  DescriptorWorkspace descriptor_workspace_;
  DescriptorBlock descriptors_;
  std::vector<std::span<const double>> columns_;
  std::vector<double> height_above_nominal_;
};

}  // namespace foothold
