#include "foothold/harness/sample_collector.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "foothold/control/standing_pose.hpp"
#include "foothold/control/walk_path.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kPrimitiveColumns{"K1",
                                                 "K2",
                                                 "K3",
                                                 "K4",
                                                 "slip",
                                                 "trial",
                                                 "leg",
                                                 "primitive",
                                                 "height",
                                                 "yaw_deg",
                                                 "tripod",
                                                 "sweep",
                                                 "offset_u",
                                                 "offset_v",
                                                 "target_z",
                                                 "slip_distance",
                                                 "sliding_distance",
                                                 "intended_motion",
                                                 "run_seed",
                                                 "fell"};

// The columns of walkStanceRow() (random and families strategies), with the
// strategy's text fields after the stance index.
std::vector<std::string> walkStanceColumns(std::initializer_list<std::string> texts) {
  std::vector<std::string> columns{"K1", "K2", "K3", "K4", "slip", "trial", "leg", "stance"};
  columns.insert(columns.end(), texts);
  for (const char* name : {"target_x", "target_y", "target_z", "slip_distance", "sliding_distance",
                           "intended_motion", "fell"}) {
    columns.emplace_back(name);
  }
  return columns;
}

// The strategy's columns followed by the terrain descriptors of the cell
// (features/terrain_descriptors.hpp), in their fixed order.
std::vector<std::string> withDescriptorColumns(std::vector<std::string> columns) {
  for (std::string_view name : descriptorNames())
    columns.emplace_back(name);
  return columns;
}

// The walk strategies' columns: the descriptors, then the nominal foothold
// the search was centred on and the foothold's height above its cell's
// (selection/slip_model_planner.hpp).
std::vector<std::string> withWalkInputColumns(std::vector<std::string> columns) {
  columns = withDescriptorColumns(std::move(columns));
  columns.emplace_back("nominal_x");
  columns.emplace_back("nominal_y");
  columns.emplace_back(kHeightAboveNominal);
  return columns;
}

bool coefficientsKnown(const TerrainCoefficients& k) {
  return std::isfinite(k.k1) && std::isfinite(k.k2) && std::isfinite(k.k3) && std::isfinite(k.k4);
}

// Appends ",<formatted v>" to a record.
void field(std::string& row, double v) {
  row += ',';
  row += formatNumber(v);
}
void field(std::string& row, const std::string& text) {
  row += ',';
  row += text;
}

// The record's K1..K4 and slip.
std::string beginRow(const StanceRecord& s) {
  std::string row = formatNumber(s.coefficients.k1);
  for (double v : {s.coefficients.k2, s.coefficients.k3, s.coefficients.k4, s.slip})
    field(row, v);
  return row;
}

// The record of stance k of a walk (random and families strategies): K1..K4,
// slip, trial, leg, stance, the strategy's text fields (seeds, family), the
// target, the slip measures and fell.
std::string walkStanceRow(const StanceRecord& s, std::size_t trial, std::size_t k,
                          std::initializer_list<std::string> texts, bool fell) {
  std::string row = beginRow(s);
  field(row, std::to_string(trial));
  field(row, std::string(legName(s.leg)));
  field(row, std::to_string(k));
  for (const std::string& text : texts)
    field(row, text);
  for (double v : {s.target.x(), s.target.y(), s.target.z(), s.slip_distance, s.sliding_distance,
                   s.intended_motion}) {
    field(row, v);
  }
  field(row, std::string(fell ? "1" : "0"));
  return row;
}

// Appends the descriptors of the cell under `target` on the walk's terrain
// (the map every collection planner reads); NaN off the map.
void descriptorFields(std::string& row, const HeightGrid& terrain, const Eigen::Vector3d& target) {
  const std::optional<CellIndex> cell = cellContaining(terrain.geometry(), target.head<2>());
  DescriptorVector d;
  if (cell) {
    d = computeDescriptors(terrain, nullptr, *cell);
  } else {
    d.fill(kNaN);
  }
  for (double v : d)
    field(row, v);
}

// Appends the stance's nominal foothold and the height of the cell under
// `target` above the cell under it on the walk's terrain (NaN off the map).
void nominalFields(std::string& row, const HeightGrid& terrain, const StanceRecord& s) {
  field(row, s.nominal_xy.x());
  field(row, s.nominal_xy.y());
  const std::optional<CellIndex> cell = cellContaining(terrain.geometry(), s.target.head<2>());
  const std::optional<CellIndex> nominal =
      s.nominal_xy.allFinite() ? cellContaining(terrain.geometry(), s.nominal_xy) : std::nullopt;
  field(row, cell && nominal ? terrain(*cell) - terrain(*nominal) : kNaN);
}

WalkSetup baseSetup(const CollectionProtocol& protocol, double distance, std::uint64_t seed) {
  WalkSetup setup;
  setup.path = {PathSegment{PathSegment::Kind::kForward, distance}};
  setup.planner.kind = PlannerSpec::Kind::kRandom;
  setup.planner.random = protocol.planner;
  if (protocol.policy) {
    setup.planner.kind = PlannerSpec::Kind::kLearned;
    setup.planner.model = protocol.policy;
    setup.planner.selector.window = protocol.planner.window;
    setup.planner.selector.certainty = protocol.planner.certainty;
  }
  if (protocol.gait) setup.gait = *protocol.gait;
  setup.seed = seed;
  setup.record_trajectory = false;
  return setup;
}

}  // namespace

std::string_view stanceFailure(const StanceRecord& stance, const WalkResult& walk,
                               double fall_window) noexcept {
  if (!stance.achievable) return "no_support";
  if (walk.fell && stance.start_time <= walk.fall_time &&
      stance.start_time >= walk.fall_time - fall_window) {
    return "fall";
  }
  return "none";
}

SampleCollector::SampleCollector(CollectionProtocol protocol) : protocol_(std::move(protocol)) {
  protocol_.validate();
  centres_.fill(Eigen::Vector2d::Constant(kNaN));
  if (protocol_.strategy == CollectionStrategy::kRandom) {
    columns_ = withWalkInputColumns(walkStanceColumns({"terrain_seed", "run_seed"}));
    return;
  }
  if (protocol_.strategy == CollectionStrategy::kFamilies) {
    std::vector<std::string> columns = walkStanceColumns({"family", "scene_seed", "run_seed"});
    columns.emplace_back("failure");
    columns.emplace_back("measured_slip");
    columns_ = withWalkInputColumns(std::move(columns));
    return;
  }
  columns_ = withDescriptorColumns(kPrimitiveColumns);
  const PrimitiveStrategyParams& p = protocol_.primitives;
  flat_ = HeightGrid(terrainGeometry(p.terrain_size), 0.0);

  // The probe: the same walk on flat ground with nominal footholds. The
  // first searched stance of each leg is where the flat-ground gait puts
  // that foot; its primitive is centred there.
  WalkSetup probe =
      baseSetup(protocol_, p.distance, deriveSeed(protocol_.seed, SeedStream::kCollectionProbe, 0));
  probe.planner.kind = PlannerSpec::Kind::kNominal;
  probe.terrain = flat_;
  const WalkResult result = runWalk(probe);
  std::array<bool, kLegCount> found{};
  for (const StanceRecord& s : result.stances) {
    const auto l = static_cast<std::size_t>(s.leg);
    if (!s.searched || found[l]) continue;
    found[l] = true;
    centres_[l] = s.target.head<2>();
  }
  for (int l = 0; l < kLegCount; ++l) {
    if (!found[static_cast<std::size_t>(l)]) {
      throw InputError("collection protocol: the probe walk of " + std::to_string(p.distance) +
                       " m gave leg " + std::string(legName(l)) +
                       " no complete stance on a searched foothold; use a longer distance");
    }
  }
}

std::string SampleCollector::header() const {
  std::string h;
  for (const std::string& c : columns_) {
    if (!h.empty()) h += ',';
    h += c;
  }
  return h;
}

WalkSetup SampleCollector::trialSetup(std::size_t trial) const {
  if (trial >= protocol_.trialCount()) {
    throw InputError("collection: trial " + std::to_string(trial) + " is beyond the protocol's " +
                     std::to_string(protocol_.trialCount()) + " trials");
  }
  const std::uint64_t run_seed = deriveSeed(protocol_.seed, SeedStream::kCollectionRun, trial);
  if (protocol_.strategy == CollectionStrategy::kRandom) {
    const RandomStrategyParams& r = protocol_.random;
    WalkSetup setup = baseSetup(protocol_, r.distance, run_seed);
    const std::uint64_t terrain_seed =
        deriveSeed(protocol_.seed, SeedStream::kCollectionTerrain, trial);
    setup.terrain = generateRoughTerrain(terrainGeometry(r.terrain_size), r.rough, terrain_seed);
    return setup;
  }
  if (protocol_.strategy == CollectionStrategy::kFamilies) {
    const FamilyScene scene =
        generateFamilyScene(familyOfTrial(protocol_.families, trial), familySceneSeed(trial));
    WalkSetup setup = baseSetup(protocol_, 0.0, run_seed);
    setup.terrain = scene.heights;
    setup.path = parseWalkPath(scene.path);
    setup.start = scene.start;
    return setup;
  }
  const PrimitiveStrategyParams& p = protocol_.primitives;
  const PrimitiveConfiguration c = primitiveConfiguration(p, trial);
  WalkSetup setup = baseSetup(protocol_, p.distance, run_seed);
  setup.terrain = flat_;
  for (int leg : kTripodGroups[static_cast<std::size_t>(c.tripod)]) {
    PrimitiveSpec spec;
    spec.kind = c.kind;
    spec.height = c.height;
    spec.yaw = c.yaw_deg * kRadiansPerDegree;
    spec.centre = centres_[static_cast<std::size_t>(leg)];
    spec.footprint_radius = p.footprint_radius;
    spec.mode = StampMode::kAdd;
    stampPrimitive(setup.terrain, spec);
  }
  return setup;
}

TrialSamples SampleCollector::run(std::size_t trial) const {
  const WalkSetup setup = trialSetup(trial);
  WalkResult result;
  try {
    result = runWalk(setup);
  } catch (const SimulationError& e) {
    TrialSamples failed;
    failed.trial = trial;
    failed.error = e.what();
    return failed;
  } catch (const StartPoseError& e) {
    // A scene with no standing pose at its start (reproducible, like a
    // divergence): no samples.
    TrialSamples failed;
    failed.trial = trial;
    failed.error = e.what();
    return failed;
  }
  switch (protocol_.strategy) {
    case CollectionStrategy::kRandom:
      return samplesFromRandomWalk(trial, setup, result);
    case CollectionStrategy::kPrimitives:
      return samplesFromPrimitiveWalk(trial, setup, result);
    case CollectionStrategy::kFamilies:
      return samplesFromFamilyWalk(trial, setup, result);
  }
  return {};
}

std::uint64_t SampleCollector::familySceneSeed(std::size_t trial) const {
  return deriveSeed(protocol_.seed, SeedStream::kCollectionFamilyScene, trial);
}

TrialSamples SampleCollector::samplesFromFamilyWalk(std::size_t trial, const WalkSetup& setup,
                                                    const WalkResult& result) const {
  TrialSamples out;
  out.trial = trial;
  const FamilyStrategyParams& f = protocol_.families;
  const std::string family(toString(familyOfTrial(f, trial)));
  const std::string scene_seed = std::to_string(familySceneSeed(trial));
  const std::string run_seed = std::to_string(*setup.seed);
  for (std::size_t k = 0; k < result.stances.size(); ++k) {
    const StanceRecord& s = result.stances[k];
    if (!s.searched) continue;  // the start posture: not a chosen foothold
    // The failures first: they are labelled even without a slip value.
    const std::string failure(stanceFailure(s, result, f.fall_window));
    const bool failed = failure != "none";
    StanceRecord labelled = s;
    if (!s.achievable) {
      // No search answer to take K1..K4 from: those of the cell the foot was
      // sent to (the nominal foothold, so K4 = 0), for a vertical touch-down.
      const std::optional<CellIndex> cell =
          cellContaining(setup.terrain.geometry(), s.target.head<2>());
      labelled.coefficients =
          cell ? computeCoefficients(setup.terrain, *cell, Eigen::Vector3d(0.0, 0.0, -1.0),
                                     s.target.head<2>())
               : TerrainCoefficients{kNaN, kNaN, kNaN, kNaN};
    }
    if (!coefficientsKnown(labelled.coefficients) || (!failed && !std::isfinite(s.slip))) {
      ++out.dropped;
      continue;
    }
    if (failed) labelled.slip = f.failure_slip;
    std::string row =
        walkStanceRow(labelled, trial, k, {family, scene_seed, run_seed}, result.fell);
    field(row, failure);
    field(row, s.slip);
    descriptorFields(row, setup.terrain, s.target);
    nominalFields(row, setup.terrain, s);
    out.rows.push_back(std::move(row));
  }
  return out;
}

TrialSamples SampleCollector::samplesFromRandomWalk(std::size_t trial, const WalkSetup& setup,
                                                    const WalkResult& result) const {
  TrialSamples out;
  out.trial = trial;
  const std::string terrain_seed =
      std::to_string(deriveSeed(protocol_.seed, SeedStream::kCollectionTerrain, trial));
  const std::string run_seed = std::to_string(*setup.seed);
  for (std::size_t k = 0; k < result.stances.size(); ++k) {
    const StanceRecord& s = result.stances[k];
    if (!s.searched) continue;  // the start posture: not a chosen foothold
    if (!std::isfinite(s.slip) || !coefficientsKnown(s.coefficients)) {
      ++out.dropped;
      continue;
    }
    std::string row = walkStanceRow(s, trial, k, {terrain_seed, run_seed}, result.fell);
    descriptorFields(row, setup.terrain, s.target);
    nominalFields(row, setup.terrain, s);
    out.rows.push_back(std::move(row));
  }
  return out;
}

TrialSamples SampleCollector::samplesFromPrimitiveWalk(std::size_t trial, const WalkSetup& setup,
                                                       const WalkResult& result) const {
  TrialSamples out;
  out.trial = trial;
  const PrimitiveStrategyParams& p = protocol_.primitives;
  const PrimitiveConfiguration c = primitiveConfiguration(p, trial);
  const double yaw = c.yaw_deg * kRadiansPerDegree;
  // The 3 × 3 ring K1..K3 read must lie on the primitive.
  const double max_offset = p.footprint_radius - std::sqrt(2.0) * setup.terrain.resolution();
  for (int leg : kTripodGroups[static_cast<std::size_t>(c.tripod)]) {
    const StanceRecord* first = nullptr;
    for (const StanceRecord& s : result.stances) {
      if (s.leg == leg && s.searched) {
        first = &s;
        break;
      }
    }
    if (first == nullptr || !std::isfinite(first->slip) ||
        !coefficientsKnown(first->coefficients)) {
      ++out.dropped;
      continue;
    }
    const Eigen::Vector2d offset =
        first->target.head<2>() - centres_[static_cast<std::size_t>(leg)];
    if (!(offset.norm() <= max_offset + 1e-9)) {
      ++out.dropped;
      continue;
    }
    const double u = std::cos(yaw) * offset.x() + std::sin(yaw) * offset.y();
    const double v = -std::sin(yaw) * offset.x() + std::cos(yaw) * offset.y();
    std::string row = beginRow(*first);
    field(row, std::to_string(trial));
    field(row, std::string(legName(leg)));
    field(row, std::string(toString(c.kind)));
    field(row, c.height);
    field(row, c.yaw_deg);
    field(row, std::to_string(c.tripod));
    field(row, std::to_string(c.sweep));
    for (double value : {u, v, first->target.z(), first->slip_distance, first->sliding_distance,
                         first->intended_motion}) {
      field(row, value);
    }
    field(row, std::to_string(*setup.seed));
    field(row, std::string(result.fell ? "1" : "0"));
    descriptorFields(row, setup.terrain, first->target);
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace foothold
