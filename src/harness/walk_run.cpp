#include "foothold/harness/walk_run.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <string>

#include "foothold/control/planner_foothold_source.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/control/walking_controller.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/harness/shipped_files.hpp"
#include "foothold/mapping/heightfield_raycaster.hpp"
#include "foothold/mapping/online_terrain_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"
#include "foothold/robot/trunk_pose.hpp"

namespace foothold {
namespace {

using result_json::fallCauseJson;
using result_json::numberOrNull;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Sampling period of the trunk path whose length is the distance travelled [s].
constexpr double kDistancePeriod = 0.2;

std::uint64_t drawSeed() {
  std::random_device device;
  const auto clock = static_cast<std::uint64_t>(
      std::chrono::high_resolution_clock::now().time_since_epoch().count());
  return (static_cast<std::uint64_t>(device()) << 32) ^ device() ^ (clock * 0x9e3779b97f4a7c15ULL);
}

// The simulated structured-light sensor on the trunk, feeding the robot's
// online terrain map at the sensor's frame rate. The map also fuses the foot
// contacts, as a robot fills the ground under itself that the sensor does
// not see.
class SensorMapping {
 public:
  SensorMapping(const WalkSetup& setup, const Eigen::Vector2d& centre, std::uint64_t seed)
      : raycaster_(setup.terrain),
        sensor_(setup.sensor),
        map_(mapParams(setup), setup.terrain.geometry(), centre),
        foot_radius_(setup.model.leg().foot.radius),
        rng_(seed) {}

  /// Takes a frame when one is due (at the sensor's frame rate).
  void update(double time, const Eigen::Isometry3d& trunk_pose) {
    if (time + 1e-12 < next_frame_) return;
    next_frame_ = time + sensor_.framePeriod();
    sensor_.scan(raycaster_, trunk_pose, rng_, frame_);
    map_.integrateFrame(frame_.points, frame_.camera_position, trunk_pose.translation().head<2>());
  }
  /// The frames of a straight approach to `start_pose` over its last
  /// `distance` metres: the trunk level at the start pose's height and
  /// heading, one frame every `frame_spacing` metres, ending short of the
  /// start pose (whose own frame the walk takes). A robot keeps the map of
  /// the walk that brought it; the sensor cannot see under the trunk.
  void approach(const Eigen::Isometry3d& start_pose, double distance, double frame_spacing) {
    if (distance <= 0.0) return;
    const Eigen::Vector3d forward = start_pose.linear().col(0);
    const Eigen::Vector3d heading = Eigen::Vector3d(forward.x(), forward.y(), 0.0).normalized();
    const double yaw = std::atan2(heading.y(), heading.x());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const auto frames = static_cast<long>(std::ceil(distance / frame_spacing - 1e-9));
    for (long k = frames; k >= 1; --k) {
      pose.translation() =
          start_pose.translation() - heading * (static_cast<double>(k) * frame_spacing);
      sensor_.scan(raycaster_, pose, rng_, frame_);
      map_.integrateFrame(frame_.points, frame_.camera_position, pose.translation().head<2>());
    }
  }
  /// A foot stands on the ground at `contact_point` [m].
  void footContact(const Eigen::Vector3d& contact_point) {
    map_.integrateFootContact(contact_point, foot_radius_);
  }

  void refresh() { map_.refresh(); }
  [[nodiscard]] const HeightGrid& height() const noexcept { return map_.height(); }
  [[nodiscard]] const HeightGrid& coefficientHeight() const noexcept {
    return map_.coefficientHeight();
  }
  [[nodiscard]] const CertaintyGrid& certainty() const noexcept { return map_.certainty(); }
  [[nodiscard]] const Grid<std::uint8_t>& inferred() const noexcept { return map_.inferred(); }

 private:
  static ElevationMapParams mapParams(const WalkSetup& setup) {
    ElevationMapParams p = setup.map;
    p.resolution = setup.terrain.resolution();
    p.sensor_noise = setup.sensor.noise;
    return p;
  }

  HeightfieldRaycaster raycaster_;
  StructuredLightSensor sensor_;
  OnlineTerrainMap map_;
  double foot_radius_;
  SensorFrame frame_;
  std::mt19937_64 rng_;
  double next_frame_ = 0.0;
};

// Refreshes the sensor map before the planner reads it.
class MappedSource final : public FootholdSource {
 public:
  MappedSource(FootholdSource& inner, SensorMapping& mapping)
      : inner_(&inner), mapping_(&mapping) {}
  [[nodiscard]] std::string_view name() const noexcept override { return inner_->name(); }
  ProvidedFoothold choose(const FootholdRequest& request) override {
    mapping_->refresh();
    return inner_->choose(request);
  }
  [[nodiscard]] double terrainHeight(const Eigen::Vector2d& xy) const override {
    mapping_->refresh();
    return inner_->terrainHeight(xy);
  }

 private:
  FootholdSource* inner_;
  SensorMapping* mapping_;
};

// Records every foothold search's window for the viewer: the inner
// source answers, then the planner's workspace of that search is copied.
// Only runs with WalkSetup::record_scene get this wrapper.
class RecordingSource final : public FootholdSource {
 public:
  RecordingSource(FootholdSource& inner, const PlannerFootholdSource& planner,
                  const HeightGrid& map, const HexapodSimulation& sim, WalkRecording& recording)
      : inner_(&inner), planner_(&planner), map_(&map), sim_(&sim), recording_(&recording) {}
  [[nodiscard]] std::string_view name() const noexcept override { return inner_->name(); }
  ProvidedFoothold choose(const FootholdRequest& request) override {
    const ProvidedFoothold answer = inner_->choose(request);
    const SelectionWorkspace& w = planner_->lastWorkspace();
    RecordedSearch search;
    search.time = sim_->time();
    search.leg = request.leg;
    search.nominal = request.nominal_xy;
    search.first = w.features.first;
    search.size = w.size();
    search.q.assign(w.q.begin(), w.q.end());
    search.exclusion.reserve(w.exclusion.size());
    for (ExclusionReason e : w.exclusion)
      search.exclusion.push_back(static_cast<std::uint8_t>(e));
    if (answer.found) {
      if (const auto cell = cellContaining(map_->geometry(), answer.position.head<2>())) {
        const int r = cell->row - search.first.row;
        const int c = cell->col - search.first.col;
        if (r >= 0 && r < search.size && c >= 0 && c < search.size)
          search.chosen = r * search.size + c;
      }
    }
    recording_->searches.push_back(std::move(search));
    return answer;
  }
  [[nodiscard]] double terrainHeight(const Eigen::Vector2d& xy) const override {
    return inner_->terrainHeight(xy);
  }

 private:
  FootholdSource* inner_;
  const PlannerFootholdSource* planner_;
  const HeightGrid* map_;
  const HexapodSimulation* sim_;
  WalkRecording* recording_;
};

// What the walk knows at the moment of a fall (fall_cause.hpp).
FallEvidence fallEvidence(const HexapodSimulation& sim, const WalkingController& controller,
                          const HeightGrid& terrain,
                          const std::array<double, kLegCount>& last_out_of_reach) {
  const SimulationTruth& t = sim.truth();
  FallEvidence e;
  e.status = sim.status();
  e.time = t.time;
  e.roll = t.roll;
  e.pitch = t.pitch;
  e.last_out_of_reach = last_out_of_reach;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const LegPhase phase = controller.legPhase(l);
    if (phase == LegPhase::kStance || phase == LegPhase::kDescend) {
      e.foot_drop[ls] = controller.plannedFootCentre(l).z() - t.foot_centre[ls].z();
    }
  }
  // The lowest point of the underside relative to the terrain, on a 1 cm grid.
  const Eigen::Vector3d& size = sim.model().trunk().size;
  const int nx = static_cast<int>(std::ceil(size.x() / 0.01)) + 1;
  const int ny = static_cast<int>(std::ceil(size.y() / 0.01)) + 1;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Eigen::Vector3d local(size.x() * (static_cast<double>(i) / (nx - 1) - 0.5),
                                  size.y() * (static_cast<double>(j) / (ny - 1) - 0.5),
                                  -0.5 * size.z());
      const Eigen::Vector3d p = t.trunk_pose * local;
      const double clearance = p.z() - interpolateHeight(terrain, p.head<2>());
      if (std::isfinite(clearance) && !(clearance >= e.lowest_underside_clearance)) {
        e.lowest_underside_clearance = clearance;
        e.lowest_underside_point = p;
      }
    }
  }
  return e;
}

void validateSetup(const WalkSetup& setup) {
  if (setup.path.empty()) throw InputError("walk: the path has no segment");
  if (!(std::isfinite(setup.trajectory_rate) && setup.trajectory_rate > 0.0)) {
    throw InputError("walk: trajectory_rate must be > 0");
  }
  if (setup.record_scene && !(std::isfinite(setup.recording_rate) && setup.recording_rate > 0.0)) {
    throw InputError("walk: recording_rate must be > 0");
  }
  setup.gait.validate();
  setup.sim.validate();
  if (setup.start && !setup.start->allFinite()) throw InputError("walk: start must be finite");
  if (!(std::isfinite(setup.approach_scan) && setup.approach_scan >= 0.0 &&
        setup.approach_scan <= kMaxApproachScan)) {
    throw InputError("walk: approach_scan must be in [0, " + formatNumber(kMaxApproachScan) +
                     "] m, got " + formatNumber(setup.approach_scan));
  }
}

}  // namespace

PlannerSpec parsePlannerSpec(std::string_view text) {
  return plannerSpecFromText(
      text, text == "learned" ? defaultLearnedModelPath() : std::filesystem::path());
}

std::filesystem::path defaultLearnedModelPath() {
  if (const char* env = std::getenv("FOOTHOLD_MODEL"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env);
  }
  return shippedFile("models/learned.json");
}

std::string_view toString(MapSource source) noexcept {
  return source == MapSource::kTruth ? "truth" : "sensor";
}

MapSource parseMapSource(std::string_view text) {
  if (text == "truth") return MapSource::kTruth;
  if (text == "sensor") return MapSource::kSensor;
  throw InputError("map-source: '" + std::string(text) + "' is not one of truth, sensor");
}

Eigen::Vector3d defaultStart(const HeightGrid& terrain, const HexapodModel& model,
                             const SimulationParams& sim) {
  double reach = 0.0;  // farthest foot from the trunk centre, plus the foot
  for (const Eigen::Vector2d& foot : model.stance().feet)
    reach = std::max(reach, foot.norm());
  reach += model.leg().foot.radius;
  const GridGeometry& g = terrain.geometry();
  // 0.25 m is where the rocky scene's corridor starts; a larger robot starts
  // as far in as its footprint and the edge margin need.
  const double x = g.origin.x() + std::max(0.25, reach + sim.edge_margin + 0.03);
  const double y = g.origin.y() + 0.5 * (g.rows - 1) * g.resolution;
  return {x, y, 0.0};
}

namespace {

// The foot contacts the simulation reports, as a robot's contact sensors would.
FootContacts footContacts(const HexapodSimulation& sim) {
  const SimulationTruth& t = sim.truth();
  FootContacts contacts;
  contacts.in_contact = t.foot_contact;
  contacts.point = t.contact_point;
  contacts.sliding_velocity = t.contact_slip_velocity;
  return contacts;
}

// Samples the walk at its rates: the trajectory, the recording's frames and
// the distance travelled (the trunk's path length sampled every
// kDistancePeriod: finer sampling would add the gait's sway and vibration).
class WalkSampler {
 public:
  WalkSampler(const WalkSetup& setup, const HexapodSimulation& sim, WalkResult& result,
              double duration_bound)
      : setup_(setup),
        sim_(sim),
        result_(result),
        trajectory_every_(stepsPerSample(setup.trajectory_rate)),
        record_every_(stepsPerSample(setup.recording_rate)),
        distance_every_(std::max<std::uint64_t>(
            1, static_cast<std::uint64_t>(std::llround(kDistancePeriod / setup.sim.time_step)))),
        start_xy_(sim.truth().trunk_pose.translation().head<2>()),
        last_xy_(start_xy_) {
    if (result_.recording) {
      result_.recording->frames.reserve(
          static_cast<std::size_t>(duration_bound * setup.recording_rate) / 2 + 16);
    }
    recordFrame();
    if (setup.record_trajectory) {
      result_.trajectory.reserve(
          static_cast<std::size_t>(duration_bound * setup.trajectory_rate) / 2 + 16);
    }
    sampleTrajectory();
  }

  /// After each physics step: whatever is due.
  void afterStep() {
    if (sim_.steps() % trajectory_every_ == 0) sampleTrajectory();
    if (sim_.steps() % record_every_ == 0) recordFrame();
    if (sim_.steps() % distance_every_ == 0) addDistance();
  }

  /// At the end: the last state, unless it was just sampled.
  void finish() {
    if (sim_.steps() % trajectory_every_ != 0) sampleTrajectory();
    if (sim_.steps() % record_every_ != 0) recordFrame();
  }

  /// The last piece of the path (after the recording's certainty is taken).
  void finishDistance() {
    if (sim_.steps() % distance_every_ != 0) addDistance();
  }

  [[nodiscard]] const Eigen::Vector2d& startXY() const noexcept { return start_xy_; }

 private:
  // Physics steps between two samples at `rate` [Hz] (1 when the rate is
  // unused and unset: the recording's rate without a recording).
  [[nodiscard]] std::uint64_t stepsPerSample(double rate) const {
    if (!(rate > 0.0)) return 1;
    return std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(1.0 / (rate * setup_.sim.time_step))));
  }

  void addDistance() {
    const Eigen::Vector2d xy = sim_.truth().trunk_pose.translation().head<2>();
    result_.distance += (xy - last_xy_).norm();
    last_xy_ = xy;
  }

  void sampleTrajectory() {
    if (!setup_.record_trajectory) return;
    const SimulationTruth& t = sim_.truth();
    TrajectorySample s;
    s.time = t.time;
    s.position = t.trunk_pose.translation();
    s.roll = t.roll;
    s.pitch = t.pitch;
    s.yaw = t.yaw;
    s.feet = t.foot_centre;
    s.contact = t.foot_contact;
    result_.trajectory.push_back(s);
  }

  void recordFrame() {
    if (!result_.recording) return;
    const SimulationTruth& t = sim_.truth();
    RecordedFrame& f = result_.recording->frames.emplace_back();
    f.time = t.time;
    sim_.bodyPoses(f.bodies);
    f.contact = t.foot_contact;
    f.contact_point = t.contact_point;
    if (setup_.on_recording_frame) setup_.on_recording_frame(*result_.recording);
  }

  const WalkSetup& setup_;
  const HexapodSimulation& sim_;
  WalkResult& result_;
  std::uint64_t trajectory_every_, record_every_, distance_every_;
  Eigen::Vector2d start_xy_, last_xy_;
};

// One walk from its start posture to its end: the simulation, the planner
// and the map it reads, the controller, the stance recorder and the sampler,
// wired as a robot program would wire them, stepped by runWalk.
class ActiveWalk {
 public:
  ActiveWalk(const WalkSetup& setup, WalkResult& result)
      : setup_(setup),
        result_(result),
        sim_(setup.model, setup.terrain, setup.sim, result.seed),
        standing_(standUp()),
        planner_(makePlanner(setup.planner, result.seed ^ 0x5851f42d4c957f2dULL)) {
    sim_.place(standing_.trunk_pose, standing_.joints);
    connectPlanner();
    controller_.emplace(setup.model, setup.gait, planBodySteps(setup.path, setup.gait), *source_);
    controller_->start(sim_.sensors(), standing_.trunk_height);
    time_limit_ = controller_->durationBound();
    if (mapping_) {
      // The approach at the gait's swing speed: a frame every few millimetres.
      const double speed = 2.0 * setup.gait.step_length / setup.gait.cycle_time;
      mapping_->approach(sim_.truth().trunk_pose, setup.approach_scan,
                         speed / setup.sensor.frame_rate);
      mapping_->update(sim_.time(), sim_.truth().trunk_pose);
    }
    // Every leg starts in a stance on its start foothold, without a search.
    stances_.emplace(standing_.footholds);
    fuseContacts(footContacts(sim_), 0x3f);
    sampler_.emplace(setup, sim_, result, time_limit_);
    last_out_of_reach_.fill(kNaN);
  }

  /// False once the walk has ended: finished, out of time, stopped or fallen.
  [[nodiscard]] bool goesOn() {
    if (ended_) return false;
    if (controller_->finished()) {
      result_.completed = true;
    } else if (sim_.time() > time_limit_) {
      result_.timed_out = true;
    } else if (setup_.stop != nullptr && setup_.stop->load(std::memory_order_relaxed)) {
      result_.stopped = true;
    } else {
      return true;
    }
    return false;
  }

  /// One control cycle and one physics step.
  void step() {
    const RobotCommand& command = controller_->update(sim_.sensors());
    const FootContacts contacts = footContacts(sim_);
    const std::size_t closed_before = stances_->stances().size();
    stances_->handleEvents(controller_->events(), contacts, setup_.sim.time_step);
    recordClosedStances(closed_before);
    fuseContacts(contacts, touchedDownLegs());
    if (const std::uint8_t clamped = controller_->clampedStanceLegs(); clamped != 0) {
      for (int l = 0; l < kLegCount; ++l) {
        if ((clamped >> l) & 1U) last_out_of_reach_[static_cast<std::size_t>(l)] = sim_.time();
      }
    }
    sim_.step(command);
    stances_->observe(footContacts(sim_), setup_.sim.time_step);
    const SimulationTruth& t = sim_.truth();
    result_.max_orientation_error =
        std::max(result_.max_orientation_error, std::hypot(t.roll, t.pitch));
    sampler_->afterStep();
    if (mapping_) mapping_->update(sim_.time(), t.trunk_pose);
    if (sim_.status() != SimulationStatus::kRunning) endOnStatus();
  }

  /// The walk's summary into the result.
  void finish() {
    sampler_->finish();
    if (result_.recording && mapping_) {
      mapping_->refresh();
      result_.recording->certainty = certaintyAsValues(mapping_->certainty());
    }
    sampler_->finishDistance();
    const SimulationTruth& end = sim_.truth();
    result_.sim_time = sim_.time();
    result_.displacement = (end.trunk_pose.translation().head<2>() - sampler_->startXY()).norm();
    result_.final_heading = end.yaw;
    result_.commanded_heading = controller_->finalCommandedHeading();
    result_.heading_error = wrapAngle(result_.final_heading - result_.commanded_heading);
    result_.steps_not_achievable = controller_->stepsNotAchievable();
    result_.unreachable_targets = controller_->unreachableTargets();
    result_.clamped_swing_targets = controller_->clampedSwingTargets();
    result_.stances = stances_->takeStances();
    for (const StanceRecord& r : result_.stances) {
      if (std::isfinite(r.slip)) {
        result_.total_slip += r.slip;
        ++result_.slip_samples;
      }
    }
    result_.mean_slip = result_.slip_samples > 0 ? result_.total_slip / result_.slip_samples : kNaN;
  }

 private:
  // The start posture: six footholds chosen by the run's planner (its own
  // instance, so that the walk's random draws do not depend on it).
  StandingPose standUp() {
    result_.start = setup_.start.value_or(defaultStart(setup_.terrain, setup_.model, setup_.sim));
    std::unique_ptr<FootholdPlanner> start_planner =
        makePlanner(setup_.planner, result_.seed ^ 0x2545f4914f6cdd1dULL);
    PlannerFootholdSource start_source(setup_.model, *start_planner, setup_.terrain);
    StandingPose standing =
        chooseStandingPose(setup_.model, setup_.gait, start_source, result_.start.head<2>(),
                           result_.start.z(), setup_.start_area);
    result_.stood = Eigen::Vector3d(standing.trunk_pose.translation().x(),
                                    standing.trunk_pose.translation().y(), result_.start.z());
    result_.start_trunk_height = standing.trunk_height;
    return standing;
  }

  // The planner reads the true terrain or the sensor's map; the source
  // chain refreshes that map and records the searches when asked to.
  void connectPlanner() {
    const HeightGrid* map = &setup_.terrain;
    const CertaintyGrid* certainty = nullptr;
    const Grid<std::uint8_t>* inferred = nullptr;
    const HeightGrid* coefficient_map = nullptr;
    if (setup_.map_source == MapSource::kSensor) {
      mapping_.emplace(setup_, result_.start.head<2>(), result_.seed ^ 0xda942042e4dd58b5ULL);
      map = &mapping_->height();
      certainty = &mapping_->certainty();
      inferred = &mapping_->inferred();
      coefficient_map = &mapping_->coefficientHeight();
    }
    planner_source_.emplace(setup_.model, *planner_, *map, certainty, inferred, coefficient_map);
    source_ = &*planner_source_;
    if (mapping_) source_ = &mapped_.emplace(*planner_source_, *mapping_);
    result_.planner = std::string(planner_->name());
    if (setup_.record_scene) {
      WalkRecording& rec = result_.recording.emplace();
      rec.frame_rate = setup_.recording_rate;
      rec.planner = result_.planner;
      rec.map_source = std::string(toString(setup_.map_source));
      rec.shapes = sim_.bodyShapes();
      rec.terrain = setup_.terrain;
      source_ = &recording_source_.emplace(*source_, *planner_source_, *map, sim_, rec);
    }
  }

  // The robot stands on the ground its feet touch: the map learns it.
  void fuseContacts(const FootContacts& contacts, std::uint8_t legs) {
    if (!mapping_) return;
    for (int l = 0; l < kLegCount; ++l) {
      const auto ls = static_cast<std::size_t>(l);
      if (((legs >> l) & 1U) != 0 && contacts.in_contact[ls])
        mapping_->footContact(contacts.point[ls]);
    }
  }

  [[nodiscard]] std::uint8_t touchedDownLegs() const {
    std::uint8_t legs = 0;
    for (const GaitEvent& event : controller_->events()) {
      if (event.kind == GaitEvent::Kind::kTouchDown && event.ground_contact) {
        legs |= static_cast<std::uint8_t>(1U << event.leg);
      }
    }
    return legs;
  }

  void recordClosedStances(std::size_t closed_before) {
    if (!result_.recording) return;
    for (std::size_t k = closed_before; k < stances_->stances().size(); ++k) {
      const StanceRecord& record = stances_->stances()[k];
      result_.recording->stances.push_back(RecordedStance{record.leg, record.start_time,
                                                          record.end_time, record.first_contact,
                                                          record.last_contact, record.slip});
    }
  }

  void endOnStatus() {
    ended_ = true;
    result_.status = sim_.status();
    if (isFall(sim_.status())) {
      result_.fell = true;
      result_.fall_time = sim_.time();
      result_.fall_cause =
          classifyFall(fallEvidence(sim_, *controller_, setup_.terrain, last_out_of_reach_));
    }
  }

  const WalkSetup& setup_;
  WalkResult& result_;
  HexapodSimulation sim_;
  StandingPose standing_;
  std::unique_ptr<FootholdPlanner> planner_;
  std::optional<SensorMapping> mapping_;
  std::optional<PlannerFootholdSource> planner_source_;
  std::optional<MappedSource> mapped_;
  std::optional<RecordingSource> recording_source_;
  FootholdSource* source_ = nullptr;
  std::optional<WalkingController> controller_;
  std::optional<StanceRecorder> stances_;
  std::optional<WalkSampler> sampler_;
  std::array<double, kLegCount> last_out_of_reach_{};
  double time_limit_ = 0.0;  // the controller's duration bound [s]
  bool ended_ = false;
};

}  // namespace

WalkResult runWalk(const WalkSetup& setup) {
  validateSetup(setup);
  const auto wall_start = std::chrono::steady_clock::now();
  WalkResult result;
  result.seeded = setup.seed.has_value();
  result.seed = setup.seed.value_or(drawSeed());
  ActiveWalk walk(setup, result);
  while (walk.goesOn())
    walk.step();
  walk.finish();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

namespace {

std::string endReason(const WalkResult& r) {
  if (r.completed) return "completed";
  if (r.timed_out) return "timed out";
  if (r.stopped) return "stopped";
  return std::string(toString(r.status));
}

}  // namespace

void writeWalkResults(const WalkResult& r, const WalkSetup& setup,
                      const std::filesystem::path& dir) {
  writeFileAtomically(dir / "trajectory.csv", [&r](std::ostream& out) {
    out << "time,x,y,z,roll,pitch,yaw";
    for (int l = 0; l < kLegCount; ++l) {
      const std::string n(legName(l));
      out << ',' << n << "_x," << n << "_y," << n << "_z," << n << "_contact";
    }
    out << '\n';
    for (const TrajectorySample& s : r.trajectory) {
      out << formatNumber(s.time);
      for (double v : {s.position.x(), s.position.y(), s.position.z(), s.roll, s.pitch, s.yaw}) {
        out << ',';
        out << formatNumber(v);
      }
      for (int l = 0; l < kLegCount; ++l) {
        const auto ls = static_cast<std::size_t>(l);
        for (int k = 0; k < 3; ++k) {
          out << ',';
          out << formatNumber(s.feet[ls][k]);
        }
        out << ',' << (s.contact[ls] ? 1 : 0);
      }
      out << '\n';
    }
  });
  writeFileAtomically(dir / "stances.csv", [&r](std::ostream& out) {
    out << "leg,start_time,end_time,K1,K2,K3,K4,Q,searched,achievable,ground_contact,"
           "target_x,target_y,target_z,slip_distance,sliding_distance,intended_motion,slip\n";
    for (const StanceRecord& s : r.stances) {
      out << legName(s.leg);
      for (double v : {s.start_time, s.end_time, s.coefficients.k1, s.coefficients.k2,
                       s.coefficients.k3, s.coefficients.k4, s.q}) {
        out << ',';
        out << formatNumber(v);
      }
      out << ',' << (s.searched ? 1 : 0) << ',' << (s.achievable ? 1 : 0) << ','
          << (s.ground_contact ? 1 : 0);
      for (double v : {s.target.x(), s.target.y(), s.target.z(), s.slip_distance,
                       s.sliding_distance, s.intended_motion, s.slip}) {
        out << ',';
        out << formatNumber(v);
      }
      out << '\n';
    }
  });
  nlohmann::json j;
  j["fell"] = r.fell;
  j["fall_time_s"] = numberOrNull(r.fall_time);
  if (r.fell) {
    j["fall_cause"] = fallCauseJson(r.fall_cause);
  } else {
    j["fall_cause"] = nullptr;
  }
  j["end"] = endReason(r);
  j["completed"] = r.completed;
  j["timed_out"] = r.timed_out;
  j["distance_m"] = r.distance;
  j["displacement_m"] = r.displacement;
  j["heading_error_deg"] = r.heading_error * kDegreesPerRadian;
  j["final_heading_deg"] = r.final_heading * kDegreesPerRadian;
  j["commanded_heading_deg"] = r.commanded_heading * kDegreesPerRadian;
  j["max_orientation_error_deg"] = r.max_orientation_error * kDegreesPerRadian;
  j["mean_slip"] = numberOrNull(r.mean_slip);
  j["total_slip"] = r.total_slip;
  j["stances"] = r.stances.size();
  j["slip_samples"] = r.slip_samples;
  j["steps_not_achievable"] = r.steps_not_achievable;
  j["unreachable_stance_targets"] = r.unreachable_targets;
  j["clamped_swing_targets"] = r.clamped_swing_targets;
  j["sim_time_s"] = r.sim_time;
  j["wall_time_s"] = r.wall_time;
  j["real_time_factor"] = r.wall_time > 0.0 ? r.sim_time / r.wall_time : 0.0;
  j["seed"] = r.seed;
  j["seeded"] = r.seeded;
  j["planner"] = r.planner;
  j["map_source"] = std::string(toString(setup.map_source));
  if (setup.map_source == MapSource::kSensor) {
    j["approach_scan"] = setup.approach_scan;
    j["coefficient_smoothing"] =
        std::string(coefficientSmoothingName(setup.map.coefficient_smoothing));
  }
  j["select_at"] = std::string(toString(setup.gait.select_at));
  j["robot"] = setup.model.name();
  j["start"] = {
      {"x", r.start.x()}, {"y", r.start.y()}, {"yaw_deg", r.start.z() * kDegreesPerRadian}};
  j["start_posture"] = {
      {"x", r.stood.x()}, {"y", r.stood.y()}, {"trunk_height_m", r.start_trunk_height}};
  // The engine settings change the slip a run measures: a result names them.
  j["simulation"] = {{"time_step_s", setup.sim.time_step},
                     {"solver", setup.sim.direct_solver ? "direct" : "quickstep"},
                     {"solver_iterations", setup.sim.solver_iterations},
                     {"solver_relaxation", setup.sim.solver_relaxation}};
  writeFileAtomically(dir / "summary.json", j.dump(2) + "\n");
  if (r.recording) saveWalkRecording(*r.recording, dir / kWalkRecordingFileName);
}

}  // namespace foothold
