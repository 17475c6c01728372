// Parameters of the tripod gait and of body control, loadable from YAML.
//
// One struct (GaitParams) with documented defaults sized for Ragno
// (configs/gait.yaml lists every key with its default and unit;
// docs/control.md explains each). Distances are metres, times seconds,
// speeds metres per second; angles are degrees in YAML keys ending in _deg
// and radians in the struct. Parsing is strict: an unknown key, a value of
// the wrong type or out of range is an InputError naming the key.
#pragma once

#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foothold {

/// When the swing legs choose their footholds (Belter et al. 2010, §IV-B).
enum class FootholdTiming {
  /// At the end of the nominal swing, then move over the chosen cell and put
  /// the foot down (the paper's timing; default).
  kEndOfSwing,
  /// Before the swing; the swing then goes straight to the chosen cell,
  /// clearing the mapped terrain along its path (the paper's "next step").
  kBeforeSwing,
};

/// "end-of-swing" / "before-swing".
[[nodiscard]] std::string_view toString(FootholdTiming timing) noexcept;
/// Parses "end-of-swing" / "before-swing"; InputError naming the text otherwise.
[[nodiscard]] FootholdTiming parseFootholdTiming(std::string_view text);

/// Where a swing foot goes when no foothold passes every test at any trunk
/// clearance (a step "not achievable").
enum class UnachievableFallback {
  /// The nominal foothold, at the height its leg expected (the default).
  kNominal,
  /// The planner's choice at the present clearance with the support tests
  /// off (foot support and the trunk-support bound; reachability still
  /// holds), and the nominal foothold only when even that finds nothing.
  kRelaxed,
};

/// "nominal" / "relaxed".
[[nodiscard]] std::string_view toString(UnachievableFallback fallback) noexcept;
/// Parses "nominal" / "relaxed"; InputError naming the text otherwise.
[[nodiscard]] UnachievableFallback parseUnachievableFallback(std::string_view text);

/// Tripod gait, swing trajectory, foothold search and body control.
struct GaitParams {
  /// Trunk advance per half-cycle (one tripod's stance) walking forward or back [m], (0, 0.1].
  double step_length = 0.04;
  /// Trunk sideways shift per half-cycle walking left or right [m], (0, 0.1].
  double lateral_step_length = 0.03;
  /// Trunk rotation per half-cycle when turning [rad], (0, 30°].
  double turn_step = 8.0 * std::numbers::pi / 180.0;
  /// Swing apex above the higher of lift-off and touch-down point [m], (0, 0.1].
  double step_height = 0.025;
  /// Duration of the two transfer phases of a full gait cycle [s], (0.1, 10]:
  /// each half-cycle's swing (and body motion) takes cycle_time / 2; the
  /// placement of the feet after it is extra.
  double cycle_time = 1.0;
  /// Trunk clearance to walk at [m]; unset = the model's nominal stance
  /// height. Must lie within the model's min/max trunk height.
  std::optional<double> trunk_height;

  /// Angle of the foot's final approach below the horizontal [rad], [30°, 90°]:
  /// the foot comes down along f = cos·(horizontal swing direction) − sin·z,
  /// the touch-down direction that K3 is computed with.
  double touchdown_angle = 75.0 * std::numbers::pi / 180.0;
  /// The approach starts this far before the expected foothold, along f [m], (0, 0.05].
  double approach_distance = 0.01;
  /// Foot speed while coming down and searching for ground [m/s], (0, 1].
  double touchdown_speed = 0.08;
  /// Deepest a swing foot searches below the expected foothold before it
  /// gives up and stays there [m], (0, 0.15].
  double max_reach_depth = 0.05;
  /// After contact the foot target is pressed this far further along f [m], [0, 0.01].
  double press_depth = 0.002;
  /// Speed of the move over a foothold chosen after the swing [m/s], (0, 2].
  double adjust_speed = 0.2;
  /// Lift over the terrain during that move [m], [0, 0.05].
  double adjust_clearance = 0.01;
  /// The swing clears the mapped terrain along its path by this much (foot
  /// surface above terrain) [m], [0, 0.1]: with before-swing timing always,
  /// with end-of-swing timing when swing_over_mapped_terrain is on.
  double swing_margin = 0.01;
  /// End-of-swing timing: raise the swing apex over the mapped terrain
  /// between lift-off and the nominal foothold (not in the paper, whose
  /// swing height is fixed: on stones taller than step_height the swing foot
  /// then catches a stone's side and the stance feet slide).
  bool swing_over_mapped_terrain = true;
  /// End-of-swing timing with swing_over_mapped_terrain: the swing ends
  /// swing_margin above the highest mapped terrain within the foot's radius
  /// plus this of its end point, not at the nominal foothold's own height
  /// (the paper's). A nominal foothold in a gap then no longer draws the
  /// descending foot into the stone beside it before the foothold is chosen
  /// [m], [0, 0.05]; 0 = the paper's end height.
  double swing_end_radius = 0.01;
  /// A swing foot that touches the terrain after it has left the ground
  /// (it struck a stone's side or a step's nose that the swing path was
  /// meant to clear) is lifted at swing_reflex_speed while the contact lasts,
  /// by at most this much, and stays that much higher for the rest of its
  /// swing; the move over the chosen foothold then starts from there (not in
  /// the paper; a stumble reflex) [m], [0, 0.05]; 0 = off.
  double swing_reflex_lift = 0.0;
  /// The speed of that lift [m/s], (0, 1].
  double swing_reflex_speed = 0.2;
  FootholdTiming select_at = FootholdTiming::kEndOfSwing;

  /// When > 0, the trunk's underside is also kept at least this far above
  /// the highest mapped terrain under the trunk (its footprint grown by 2 cm)
  /// at the start and end of each half-cycle, within the model's largest
  /// clearance (not in the paper, whose body height follows the footholds
  /// only: on the rocky scene the trunk then came down on stones its feet had
  /// walked around) [m], [0, 0.1]; 0 = off.
  double trunk_terrain_clearance = 0.03;
  /// When > 0, a swing foot may not choose a foothold so low that the mean of
  /// the six footholds would leave the trunk, at the model's largest
  /// clearance, less than this far above the highest mapped terrain under it
  /// (in a gap between stones the feet could reach, but the trunk would come
  /// down on the stones) [m], [0, 0.1]; 0 = off. The bound acts through the
  /// planner's reachability test, so every planner honours it; a nominal
  /// foothold below it makes the step "not achievable".
  double trunk_support_clearance = 0.015;
  /// The support a chosen foothold must have: no mapped cell within
  /// foot_support_radius of it higher or lower than it by more than
  /// foot_support_drop. A foot slips a few millimetres in every stance; at a
  /// stone's edge that takes it over the edge, at the foot of a wall it
  /// wedges. The default radius is the foot's (8 mm) plus 14 mm; when no
  /// foothold has that much support the search tries smaller discs for the
  /// lower cells (footSupportRadii) before the step counts as not
  /// achievable; higher cells are always tested within the full radius, so a
  /// small disc never accepts the floor of a gap or pit. The test
  /// acts through the planner's reachability test, so every planner honours
  /// it [m], radius [0, 0.1] (0 = off), drop (0, 1].
  double foot_support_radius = 0.022;
  double foot_support_drop = 0.015;
  /// Where a foot goes when its step is not achievable.
  UnachievableFallback unachievable_fallback = UnachievableFallback::kNominal;
  /// Largest speed of the commanded trunk height [m/s], (0, 1].
  double height_rate = 0.05;
  /// Step of the trunk-height search when no foothold is acceptable [m], (0, 0.05].
  double height_search_step = 0.01;
  /// Integral gain of the roll/pitch levelling [1/s], [0, 50]; 0 disables it.
  double levelling_gain = 2.0;
  /// Limit of the levelling correction of roll and pitch [rad], [0, 45°].
  double max_levelling = 20.0 * std::numbers::pi / 180.0;
  /// Fraction of the footholds' pitch (control/foothold_pitch.hpp) the
  /// levelling holds the trunk at instead of level, [0, 1]; 0 (the paper's
  /// level trunk) by default, 1 on stairs (docs/control.md "Body control").
  double pitch_follows_footholds = 0.0;
  /// With pitch_follows_footholds > 0: follow only the footholds' pitch
  /// less the median pitch of the mapped ground under the feet (stepPitch),
  /// so that an incline keeps a level trunk and a flight of steps does not.
  bool pitch_steps_only = false;
  /// Pitch the levelling ignores before following (softDeadBand) [rad],
  /// [0, 45°]; 0 by default.
  double pitch_dead_band = 0.0;
  /// Standing time before the first step and after the last [s], [0, 10].
  double stand_time = 0.3;

  /// Throws InputError naming the first field out of range (YAML key names).
  void validate() const;
};

/// The support radii a foothold search tries, largest first: the gait's
/// foot_support_radius, then 5 mm less each time while it stays 2 mm wider
/// than the foot ({0} when the support test is off).
[[nodiscard]] std::vector<double> footSupportRadii(double foot_radius, const GaitParams& gait);

/// Parses gait YAML text (keys as in configs/gait.yaml; every key optional,
/// missing ones keep their defaults); `source` prefixes error messages.
[[nodiscard]] GaitParams parseGaitParams(std::string_view yaml_text,
                                         std::string_view source = "<gait yaml>");
/// Reads and parses a gait file.
[[nodiscard]] GaitParams loadGaitParams(const std::filesystem::path& path);

}  // namespace foothold
