// One simulated walk: simulator + walking controller + foothold planner +
// optional sensor mapping + measurements, as a library call.
//
// runWalk() is what `foothold walk` runs, and what data collection runs by
// the thousand in parallel threads (each call owns its simulation; the
// setup is read-only and may be shared). It places the robot standing at the
// start pose, walks the path with the chosen planner reading either the true
// terrain or the elevation map the structured-light sensor builds on the
// way, and measures per stance phase of each foot the slippage r = d / |f|
// (docs/design.md "Slippage": d the distance between the foot's contact position
// at the start and at the end of the stance, |f| the length of the intended
// foot motion relative to the trunk), the terrain coefficients of the cell
// it landed on, falls, the trunk pose over time, the orientation error
// √(roll² + pitch²), the heading error at the end, the distance travelled
// and the steps that were not achievable.
//
// A fall (with its cause), leaving the terrain and a time-out are results;
// bad input throws InputError, a start area where no standing pose exists
// StartPoseError, and a diverging simulation SimulationError (no result).
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/control/gait_params.hpp"
#include "foothold/control/stance_recorder.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/control/walk_path.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/grid/grid.hpp"
#include "foothold/harness/fall_cause.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"
#include "foothold/recording/walk_recording.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/selection/baseline_planners.hpp"
#include "foothold/selection/planner_spec.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/selection/surface_planner.hpp"
#include "foothold/sim/hexapod_simulation.hpp"
#include "foothold/sim/simulation_params.hpp"

namespace foothold {

/// "nominal", "random", "heuristic", "learned" (the shipped default model,
/// defaultLearnedModelPath()), or the path of a decision-surface or
/// slip-model JSON file (loaded; kLearned). InputError for anything else.
[[nodiscard]] PlannerSpec parsePlannerSpec(std::string_view text);
/// The model `--planner learned` loads: $FOOTHOLD_MODEL when set, else
/// models/learned.json of the source tree.
[[nodiscard]] std::filesystem::path defaultLearnedModelPath();

/// Where the planner's terrain comes from.
enum class MapSource {
  kTruth,   ///< the terrain itself (the paper's experiments)
  kSensor,  ///< the CAS elevation map built by the structured-light sensor on the trunk
};
/// "truth" / "sensor".
[[nodiscard]] std::string_view toString(MapSource source) noexcept;
/// Parses "truth" / "sensor"; InputError naming the text otherwise.
[[nodiscard]] MapSource parseMapSource(std::string_view text);

/// Everything a walk needs. Read-only during runWalk.
/// Default and largest WalkSetup::approach_scan [m].
inline constexpr double kDefaultApproachScan = 0.5;
inline constexpr double kMaxApproachScan = 10.0;

struct WalkSetup {
  HexapodModel model;
  HeightGrid terrain;  ///< complete (no NaN), metres
  GaitParams gait;
  SimulationParams sim;
  std::vector<PathSegment> path;  ///< at least one segment
  PlannerSpec planner;
  MapSource map_source = MapSource::kTruth;
  StructuredLightSensorParams sensor;  ///< kSensor: the sensor on the trunk
  ElevationMapParams map;  ///< kSensor: resolution and noise are set from the terrain and sensor
  /// Start (x, y, yaw) [m, m, rad]; unset = defaultStart(terrain, model).
  std::optional<Eigen::Vector3d> start;
  /// Where around the start the start posture may stand. The start posture
  /// chooses its footholds with the run's planner over the true terrain (the
  /// robot is put down by hand: its sensor has not yet seen under it).
  StartAreaParams start_area;
  /// kSensor: the map starts with the sensor frames of a straight approach
  /// over this many metres to the start pose, trunk level at the start
  /// height, as if the robot had walked there (a robot keeps the map of the
  /// walk that brought it). Without it the ground under the robot and the
  /// first stride ahead are unseen: the stripe falls 0.3 m ahead of the
  /// trunk. [0, kMaxApproachScan] m; 0 = put down by hand.
  double approach_scan = kDefaultApproachScan;
  /// Seed of the run; unset = drawn from std::random_device and the clock
  /// (non-deterministic, as in the paper) and reported in the result.
  std::optional<std::uint64_t> seed;
  /// Trajectory samples per second [Hz], > 0; rounded to a whole number of
  /// physics steps (50 Hz: every third step of the default 1/150 s).
  double trajectory_rate = 50.0;
  bool record_trajectory = true;  ///< false: keep no trajectory (data collection)
  /// Also collect the viewer's recording (WalkResult::recording,
  /// docs/recording.md). Off by default: without it runWalk records nothing
  /// for the viewer and wraps no source.
  bool record_scene = false;
  double recording_rate = 50.0;  ///< record_scene: frames per second [Hz], > 0
  /// record_scene: called on runWalk's thread after each recorded frame with
  /// the recording so far (the live viewer copies what is new); may be empty.
  std::function<void(const WalkRecording&)> on_recording_frame;
  /// Asked every physics step when set: true ends the walk at once, with
  /// WalkResult::stopped (a signal, a caller's deadline). Not owned.
  const std::atomic<bool>* stop = nullptr;
};

/// Default start: level, facing +x, centred in y, 0.25 m in from the low-x
/// edge (where the rocky scene's corridor starts), or farther in when the
/// robot's footprint and the simulator's edge margin need it.
[[nodiscard]] Eigen::Vector3d defaultStart(const HeightGrid& terrain, const HexapodModel& model,
                                           const SimulationParams& sim);

/// One trajectory sample (true state).
struct TrajectorySample {
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< trunk [m]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;           ///< trunk [rad]
  std::array<Eigen::Vector3d, kLegCount> feet{};       ///< foot centres [m]
  std::array<bool, kLegCount> contact{};
};

/// Everything a walk measured.
struct WalkResult {
  std::uint64_t seed = 0;                                ///< the seed the run used (replay with it)
  bool seeded = false;                                   ///< the seed was given, not drawn
  SimulationStatus status = SimulationStatus::kRunning;  ///< kRunning: ended normally or timed out
  bool completed = false;                                ///< the controller finished the whole path
  bool timed_out = false;  ///< the walk exceeded the controller's duration bound
  bool stopped = false;    ///< WalkSetup::stop ended the walk before its end
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();  ///< [s]
  FallCause fall_cause;  ///< why it fell (kNone without a fall; fall_cause.hpp)
  /// Horizontal path length of the trunk, sampled every 0.2 s (finer
  /// sampling would add the gait's sway and vibration) [m].
  double distance = 0.0;
  double displacement = 0.0;           ///< straight-line horizontal start → end [m]
  double final_heading = 0.0;          ///< true yaw at the end [rad]
  double commanded_heading = 0.0;      ///< start yaw + the path's turns [rad]
  double heading_error = 0.0;          ///< final − commanded, wrapped [rad]
  double max_orientation_error = 0.0;  ///< max √(roll² + pitch²) [rad]
  double mean_slip = std::numeric_limits<double>::quiet_NaN();  ///< over stances with a slip value
  double total_slip = 0.0;                                      ///< sum of those slips
  int slip_samples = 0;                                         ///< stances with a slip value
  int steps_not_achievable = 0;
  std::int64_t unreachable_targets = 0;    ///< control steps with a clamped stance-leg target
  std::int64_t clamped_swing_targets = 0;  ///< control steps with a clamped swing-foot target
  double sim_time = 0.0;                   ///< simulated [s]
  double wall_time = 0.0;                  ///< [s]
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< x, y, yaw used
  /// Where the start posture put the trunk (x, y, yaw), within the start area.
  Eigen::Vector3d stood = Eigen::Vector3d::Zero();
  double start_trunk_height = 0.0;    ///< the start posture's trunk clearance [m]
  std::string planner;                ///< planner name
  std::vector<StanceRecord> stances;  ///< completed stances, in order of lift-off
  std::vector<TrajectorySample> trajectory;
  /// The viewer's recording when WalkSetup::record_scene was on.
  std::optional<WalkRecording> recording;
};

/// Runs one walk (see the header comment).
[[nodiscard]] WalkResult runWalk(const WalkSetup& setup);

/// Writes DIR/trajectory.csv, DIR/stances.csv and DIR/summary.json
/// (docs/walk.md), and DIR/recording.bin.gz when the result has a recording
/// (docs/recording.md), atomically; `dir` must exist.
void writeWalkResults(const WalkResult& result, const WalkSetup& setup,
                      const std::filesystem::path& dir);

}  // namespace foothold
