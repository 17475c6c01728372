#include "foothold/experiments/walk_run.hpp"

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

#include "foothold/control/planner_foothold_provider.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/control/trunk_pose.hpp"
#include "foothold/control/walking_controller.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/shipped_files.hpp"
#include "foothold/learning/csv_table.hpp"
#include "foothold/mapping/heightfield_raycaster.hpp"
#include "foothold/mapping/online_terrain_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"
#include "json_fields.hpp"

namespace foothold {
namespace {

using experiments_detail::fallCauseJson;
using experiments_detail::numberOrNull;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Sampling period of the trunk path whose length is the distance travelled [s].
constexpr double kDistancePeriod = 0.2;

std::uint64_t drawSeed() {
  std::random_device device;
  const auto clock = static_cast<std::uint64_t>(
      std::chrono::high_resolution_clock::now().time_since_epoch().count());
  return (static_cast<std::uint64_t>(device()) << 32) ^ device() ^ (clock * 0x9e3779b97f4a7c15ULL);
}

std::unique_ptr<FootholdPlanner> makePlanner(const PlannerSpec& spec, std::uint64_t seed) {
  switch (spec.kind) {
    case PlannerSpec::Kind::kNominal:
      return std::make_unique<NominalPlanner>(spec.nominal_window);
    case PlannerSpec::Kind::kRandom:
      return std::make_unique<RandomPlanner>(spec.random, seed);
    case PlannerSpec::Kind::kHeuristic:
      return std::make_unique<HeuristicPlanner>(spec.heuristic);
    case PlannerSpec::Kind::kLearned:
      if (spec.model) return std::make_unique<SlipModelSelector>(spec.model, spec.selector);
      if (!spec.surface) {
        throw InputError("planner: the learned planner needs a decision surface or a slip model");
      }
      return std::make_unique<FootholdSelector>(spec.surface, spec.selector);
  }
  throw InputError("planner: unknown kind");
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
  [[nodiscard]] const Grid<double>& certainty() const noexcept { return map_.certainty(); }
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
class MappedProvider final : public FootholdProvider {
 public:
  MappedProvider(FootholdProvider& inner, SensorMapping& mapping)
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
  FootholdProvider* inner_;
  SensorMapping* mapping_;
};

// Records every foothold search's window for the viewer: the inner
// provider answers, then the planner's workspace of that search is copied.
// Only runs with WalkSetup::record_scene get this wrapper.
class RecordingProvider final : public FootholdProvider {
 public:
  RecordingProvider(FootholdProvider& inner, const PlannerFootholdProvider& planner,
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
  FootholdProvider* inner_;
  const PlannerFootholdProvider* planner_;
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

std::string_view toString(PlannerSpec::Kind kind) noexcept {
  switch (kind) {
    case PlannerSpec::Kind::kNominal:
      return "nominal";
    case PlannerSpec::Kind::kRandom:
      return "random";
    case PlannerSpec::Kind::kHeuristic:
      return "heuristic";
    case PlannerSpec::Kind::kLearned:
      return "learned";
  }
  return "?";
}

PlannerSpec parsePlannerSpec(std::string_view text) {
  PlannerSpec spec;
  if (text == "nominal") {
    spec.kind = PlannerSpec::Kind::kNominal;
  } else if (text == "random") {
    spec.kind = PlannerSpec::Kind::kRandom;
  } else if (text == "heuristic") {
    spec.kind = PlannerSpec::Kind::kHeuristic;
  } else {
    const std::filesystem::path path =
        text == "learned" ? defaultLearnedModelPath() : std::filesystem::path{std::string(text)};
    if (path.extension() != ".json") {
      throw InputError("planner: '" + std::string(text) +
                       "' is not nominal, random, heuristic, learned or a decision-surface or "
                       "slip-model .json file");
    }
    if (text == "learned" && !std::filesystem::exists(path)) {
      throw InputError("planner learned: the default model " + path.string() +
                       " does not exist (train one with `foothold train --out FILE` and set "
                       "FOOTHOLD_MODEL, or give the model file as the planner)");
    }
    spec.kind = PlannerSpec::Kind::kLearned;
    if (modelFileKind(path) == kSlipModelKind) {
      spec.model = std::make_shared<const SlipModel>(loadSlipModel(path));
    } else {
      spec.surface = std::make_shared<const DecisionSurface>(DecisionSurface::load(path));
    }
  }
  return spec;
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

WalkResult runWalk(const WalkSetup& setup) {
  validateSetup(setup);
  const auto wall_start = std::chrono::steady_clock::now();
  WalkResult result;
  result.seeded = setup.seed.has_value();
  result.seed = setup.seed.value_or(drawSeed());
  const HexapodModel& model = setup.model;

  HexapodSimulation sim(model, setup.terrain, setup.sim, result.seed);
  result.start = setup.start.value_or(defaultStart(setup.terrain, model, setup.sim));
  // The start posture: six footholds chosen by the run's planner (its own
  // instance, so that the walk's random draws do not depend on it).
  const StandingPose standing = [&] {
    std::unique_ptr<FootholdPlanner> start_planner =
        makePlanner(setup.planner, result.seed ^ 0x2545f4914f6cdd1dULL);
    PlannerFootholdProvider start_provider(model, *start_planner, setup.terrain);
    return chooseStandingPose(model, setup.gait, start_provider, result.start.head<2>(),
                              result.start.z(), setup.start_area);
  }();
  result.stood = Eigen::Vector3d(standing.trunk_pose.translation().x(),
                                 standing.trunk_pose.translation().y(), result.start.z());
  result.start_trunk_height = standing.trunk_height;
  sim.place(standing.trunk_pose, standing.joints);

  // Planner and the map it reads.
  std::unique_ptr<FootholdPlanner> planner =
      makePlanner(setup.planner, result.seed ^ 0x5851f42d4c957f2dULL);
  std::optional<SensorMapping> mapping;
  const HeightGrid* map = &setup.terrain;
  const Grid<double>* certainty = nullptr;
  const Grid<std::uint8_t>* inferred = nullptr;
  if (setup.map_source == MapSource::kSensor) {
    mapping.emplace(setup, result.start.head<2>(), result.seed ^ 0xda942042e4dd58b5ULL);
    map = &mapping->height();
    certainty = &mapping->certainty();
    inferred = &mapping->inferred();
  }
  PlannerFootholdProvider planner_provider(model, *planner, *map, certainty, inferred);
  std::optional<MappedProvider> mapped;
  FootholdProvider* provider = &planner_provider;
  if (mapping) provider = &mapped.emplace(planner_provider, *mapping);
  result.planner = std::string(planner->name());
  std::optional<RecordingProvider> recording_provider;
  if (setup.record_scene) {
    WalkRecording& rec = result.recording.emplace();
    rec.frame_rate = setup.recording_rate;
    rec.planner = result.planner;
    rec.map_source = std::string(toString(setup.map_source));
    rec.shapes = sim.bodyShapes();
    rec.terrain = setup.terrain;
    provider = &recording_provider.emplace(*provider, planner_provider, *map, sim, rec);
  }

  WalkingController controller(model, setup.gait, planBodySteps(setup.path, setup.gait), *provider);
  controller.start(sim.sensors(), standing.trunk_height);
  if (mapping) {
    // The approach at the gait's swing speed: a frame every few millimetres.
    const double speed = 2.0 * setup.gait.step_length / setup.gait.cycle_time;
    mapping->approach(sim.truth().trunk_pose, setup.approach_scan, speed / setup.sensor.frame_rate);
    mapping->update(sim.time(), sim.truth().trunk_pose);
  }

  // Every leg starts in a stance on its start foothold, without a search.
  StanceRecorder stances(standing.footholds);
  auto footContacts = [&sim]() {
    const SimulationTruth& t = sim.truth();
    FootContacts contacts;
    contacts.in_contact = t.foot_contact;
    contacts.point = t.contact_point;
    contacts.sliding_velocity = t.contact_slip_velocity;
    return contacts;
  };
  // The robot stands on the ground its feet touch: the map learns it.
  auto fuseContacts = [&](const FootContacts& contacts, std::uint8_t legs) {
    if (!mapping) return;
    for (int l = 0; l < kLegCount; ++l) {
      const auto ls = static_cast<std::size_t>(l);
      if (((legs >> l) & 1U) != 0 && contacts.in_contact[ls])
        mapping->footContact(contacts.point[ls]);
    }
  };
  fuseContacts(footContacts(), 0x3f);

  const double dt = setup.sim.time_step;
  const auto sample_every = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(1.0 / (setup.trajectory_rate * dt))));
  const Eigen::Vector2d start_xy = sim.truth().trunk_pose.translation().head<2>();
  Eigen::Vector2d last_xy = start_xy;
  // The distance travelled is the trunk's path length sampled every
  // kDistancePeriod: finer sampling would add the gait's sway and vibration.
  const auto distance_every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(kDistancePeriod / dt)));
  auto addDistance = [&]() {
    const Eigen::Vector2d xy = sim.truth().trunk_pose.translation().head<2>();
    result.distance += (xy - last_xy).norm();
    last_xy = xy;
  };
  auto sample = [&]() {
    const SimulationTruth& t = sim.truth();
    if (!setup.record_trajectory) return;
    TrajectorySample s;
    s.time = t.time;
    s.position = t.trunk_pose.translation();
    s.roll = t.roll;
    s.pitch = t.pitch;
    s.yaw = t.yaw;
    s.feet = t.foot_centre;
    s.contact = t.foot_contact;
    result.trajectory.push_back(s);
  };
  const auto record_every = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(1.0 / (setup.recording_rate * dt))));
  auto recordFrame = [&]() {
    if (!result.recording) return;
    const SimulationTruth& t = sim.truth();
    RecordedFrame& f = result.recording->frames.emplace_back();
    f.time = t.time;
    sim.bodyPoses(f.bodies);
    f.contact = t.foot_contact;
    f.contact_point = t.contact_point;
    if (setup.on_recording_frame) setup.on_recording_frame(*result.recording);
  };
  if (result.recording) {
    result.recording->frames.reserve(
        static_cast<std::size_t>(controller.durationBound() * setup.recording_rate) / 2 + 16);
  }
  recordFrame();
  if (setup.record_trajectory) {
    result.trajectory.reserve(
        static_cast<std::size_t>(controller.durationBound() * setup.trajectory_rate) / 2 + 16);
  }
  sample();

  std::array<double, kLegCount> last_out_of_reach{};
  last_out_of_reach.fill(kNaN);
  const double time_limit = controller.durationBound();
  while (true) {
    if (controller.finished()) {
      result.completed = true;
      break;
    }
    if (sim.time() > time_limit) {
      result.timed_out = true;
      break;
    }
    if (setup.stop != nullptr && setup.stop->load(std::memory_order_relaxed)) {
      result.stopped = true;
      break;
    }
    const RobotCommand& command = controller.update(sim.sensors());
    const FootContacts contacts = footContacts();
    const std::size_t closed_before = stances.stances().size();
    stances.handleEvents(controller.events(), contacts, dt);
    if (result.recording) {
      for (std::size_t k = closed_before; k < stances.stances().size(); ++k) {
        const StanceRecord& record = stances.stances()[k];
        result.recording->stances.push_back(RecordedStance{record.leg, record.start_time,
                                                           record.end_time, record.first_contact,
                                                           record.last_contact, record.slip});
      }
    }
    std::uint8_t touched_down = 0;
    for (const GaitEvent& event : controller.events()) {
      if (event.kind == GaitEvent::Kind::kTouchDown && event.ground_contact) {
        touched_down |= static_cast<std::uint8_t>(1U << event.leg);
      }
    }
    fuseContacts(contacts, touched_down);
    if (const std::uint8_t clamped = controller.clampedStanceLegs(); clamped != 0) {
      for (int l = 0; l < kLegCount; ++l) {
        if ((clamped >> l) & 1U) last_out_of_reach[static_cast<std::size_t>(l)] = sim.time();
      }
    }
    sim.step(command);
    stances.observe(footContacts(), dt);
    const SimulationTruth& t = sim.truth();
    result.max_orientation_error =
        std::max(result.max_orientation_error, std::hypot(t.roll, t.pitch));
    if (sim.steps() % sample_every == 0) sample();
    if (sim.steps() % record_every == 0) recordFrame();
    if (sim.steps() % distance_every == 0) addDistance();
    if (mapping) mapping->update(sim.time(), t.trunk_pose);
    if (sim.status() != SimulationStatus::kRunning) {
      result.status = sim.status();
      if (isFall(sim.status())) {
        result.fell = true;
        result.fall_time = sim.time();
        result.fall_cause =
            classifyFall(fallEvidence(sim, controller, setup.terrain, last_out_of_reach));
      }
      break;
    }
  }
  if (sim.steps() % sample_every != 0) sample();
  if (sim.steps() % record_every != 0) recordFrame();
  if (result.recording && mapping) {
    mapping->refresh();
    result.recording->certainty = mapping->certainty();
  }
  if (sim.steps() % distance_every != 0) addDistance();

  const SimulationTruth& end = sim.truth();
  result.sim_time = sim.time();
  result.displacement = (end.trunk_pose.translation().head<2>() - start_xy).norm();
  result.final_heading = end.yaw;
  result.commanded_heading = controller.finalCommandedHeading();
  result.heading_error = wrapAngle(result.final_heading - result.commanded_heading);
  result.steps_not_achievable = controller.stepsNotAchievable();
  result.unreachable_targets = controller.unreachableTargets();
  result.clamped_swing_targets = controller.clampedSwingTargets();
  result.stances = stances.takeStances();
  for (const StanceRecord& r : result.stances) {
    if (std::isfinite(r.slip)) {
      result.total_slip += r.slip;
      ++result.slip_samples;
    }
  }
  result.mean_slip = result.slip_samples > 0 ? result.total_slip / result.slip_samples : kNaN;
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

namespace {

// Numbers in CSV: shortest round-trip form; NaN as "nan".
void writeNumber(std::ostream& out, double v) {
  if (std::isnan(v)) {
    out << "nan";
  } else {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.write(buffer, end - buffer);
  }
}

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
      writeNumber(out, s.time);
      for (double v : {s.position.x(), s.position.y(), s.position.z(), s.roll, s.pitch, s.yaw}) {
        out << ',';
        writeNumber(out, v);
      }
      for (int l = 0; l < kLegCount; ++l) {
        const auto ls = static_cast<std::size_t>(l);
        for (int k = 0; k < 3; ++k) {
          out << ',';
          writeNumber(out, s.feet[ls][k]);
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
        writeNumber(out, v);
      }
      out << ',' << (s.searched ? 1 : 0) << ',' << (s.achievable ? 1 : 0) << ','
          << (s.ground_contact ? 1 : 0);
      for (double v : {s.target.x(), s.target.y(), s.target.z(), s.slip_distance,
                       s.sliding_distance, s.intended_motion, s.slip}) {
        out << ',';
        writeNumber(out, v);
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
  j["heading_error_deg"] = r.heading_error * kRadToDeg;
  j["final_heading_deg"] = r.final_heading * kRadToDeg;
  j["commanded_heading_deg"] = r.commanded_heading * kRadToDeg;
  j["max_orientation_error_deg"] = r.max_orientation_error * kRadToDeg;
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
  if (setup.map_source == MapSource::kSensor) j["approach_scan"] = setup.approach_scan;
  j["select_at"] = std::string(toString(setup.gait.select_at));
  j["robot"] = setup.model.name();
  j["start"] = {{"x", r.start.x()}, {"y", r.start.y()}, {"yaw_deg", r.start.z() * kRadToDeg}};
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
