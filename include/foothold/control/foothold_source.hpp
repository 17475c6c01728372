// The controller's boundary to foothold planning.
//
// At the end of a swing (or before it, FootholdTiming) the walking
// controller asks a FootholdSource where each swing foot should land: it
// gives the leg, the nominal foothold of the flat-ground gait, the foot's
// touch-down direction f (for K3) and the trunk poses at which the foot will
// have to reach the foothold; the source answers with a point on the
// terrain or "nothing acceptable". The controller never sees maps, decision
// surfaces or planners: PlannerFootholdSource (planner_foothold_source.hpp)
// adapts the selection module's planners and a height map to this
// interface, GridNominalSource below is the trivial one. A source also
// answers terrain heights, which the controller uses to shape swing
// trajectories. All coordinates are world (map) frame, metres.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <string_view>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/grid/grid.hpp"
#include "foothold/robot/hexapod_model.hpp"

namespace foothold {

/// One foothold search.
struct FootholdRequest {
  int leg = 0;                                           ///< LF..RR
  Eigen::Vector2d nominal_xy = Eigen::Vector2d::Zero();  ///< nominal foothold [m]
  /// Unit direction of the foot's motion at touch-down (f of K3).
  Eigen::Vector3d touchdown_direction = -Eigen::Vector3d::UnitZ();
  /// Trunk pose (trunk → world) when the foot lands, and when it will lift off
  /// at the end of the coming stance: a foothold must be reachable at both.
  Eigen::Isometry3d trunk_at_touchdown = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d trunk_at_lift_off = Eigen::Isometry3d::Identity();
  /// Lowest acceptable foothold height [m]: a foothold below it would take the
  /// mean foothold height so low that the body height rule could not keep the
  /// trunk clear of the terrain under it (−infinity: no bound).
  double lowest_height = -std::numeric_limits<double>::infinity();
  /// The support a foot needs: no known map cell within support_radius [m]
  /// of the foothold may lie more than support_drop [m] below it (the foot
  /// would slide off an edge with the few millimetres every stance slips),
  /// and none within wall_radius [m] more than support_drop above it (it
  /// would stand wedged at the foot of a wall, or on the floor of a gap or a
  /// pit its leg can only enter steeply). 0 = no such test.
  double support_radius = 0.0;
  double wall_radius = 0.0;
  double support_drop = std::numeric_limits<double>::infinity();
};

/// A source's answer.
struct ProvidedFoothold {
  bool found = false;  ///< false: no acceptable foothold for this request
  /// The foothold: a point on the terrain surface (cell centre x, y and the
  /// cell's height) [m]; NaN when !found.
  Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// K1..K4 of the chosen cell (NaN where unknown).
  TerrainCoefficients coefficients{
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  /// The planner's score Q of the cell (NaN when it has none).
  double q = std::numeric_limits<double>::quiet_NaN();
};

/// Where feet may go; implementations decide how.
class FootholdSource {
 public:
  virtual ~FootholdSource() = default;
  /// Short name for reports ("nominal", "learned", ...).
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// Chooses a foothold for `request`.
  virtual ProvidedFoothold choose(const FootholdRequest& request) = 0;
  /// Terrain height at `xy` as the source knows it [m]; NaN when unknown.
  [[nodiscard]] virtual double terrainHeight(const Eigen::Vector2d& xy) const = 0;
};

/// True when the foot can stand on `foothold` (a terrain point, world) at
/// both trunk poses of `request` (isFootholdReachable), and the foothold is
/// not below the request's lowest_height.
[[nodiscard]] bool isFootholdReachableForRequest(const HexapodModel& model,
                                                 const FootholdRequest& request,
                                                 const Eigen::Vector3d& foothold);

/// True when no known cell of `map` within `edge_radius` [m] of the
/// foothold's (x, y) lies more than `drop` [m] below its height (an edge the
/// foot could slide over), and none within `wall_radius` lies more than
/// `drop` above it (a wall the foot would wedge against, or the sides of a
/// gap or pit). A radius ≤ 0 turns its test off.
[[nodiscard]] bool hasFootSupport(const HeightGrid& map, const Eigen::Vector3d& foothold,
                                  double edge_radius, double wall_radius, double drop) noexcept;

/// The nominal foothold on a height grid: the cell containing the nominal
/// point, accepted when its height is known and it is reachable. Holds
/// references: the model and the grid must outlive it; the grid may change
/// between calls (a map being built).
class GridNominalSource final : public FootholdSource {
 public:
  GridNominalSource(const HexapodModel& model, const HeightGrid& map);
  [[nodiscard]] std::string_view name() const noexcept override { return "nominal"; }
  ProvidedFoothold choose(const FootholdRequest& request) override;
  /// Bilinear height between cell centres (interpolateHeight).
  [[nodiscard]] double terrainHeight(const Eigen::Vector2d& xy) const override;

 private:
  const HexapodModel* model_;
  const HeightGrid* map_;
};

}  // namespace foothold
