#include "foothold/harness/collection_protocol.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/first_repeat.hpp"
#include "foothold/core/fnv1a.hpp"

#ifndef FOOTHOLD_VERSION
#define FOOTHOLD_VERSION "unknown"
#endif

namespace foothold {
namespace {

constexpr std::size_t kTripods = 2;
constexpr std::size_t kDefaultRandomTrials = 100;
constexpr std::size_t kDefaultTrialsPerFamily = 10;
constexpr std::size_t kQuickTrialsPerFamily = 2;

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError("collection protocol: " + message);
}

bool finitePositive(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

std::string_view toString(CollectionStrategy strategy) noexcept {
  switch (strategy) {
    case CollectionStrategy::kRandom:
      return "random";
    case CollectionStrategy::kPrimitives:
      return "primitives";
    case CollectionStrategy::kFamilies:
      return "families";
  }
  return "unknown";
}

CollectionStrategy parseCollectionStrategy(std::string_view text) {
  if (text == "random") return CollectionStrategy::kRandom;
  if (text == "primitives") return CollectionStrategy::kPrimitives;
  if (text == "families") return CollectionStrategy::kFamilies;
  throw InputError("strategy: '" + std::string(text) +
                   "' is not one of random, primitives, families");
}

TerrainFamily familyOfTrial(const FamilyStrategyParams& params, std::size_t trial) {
  if (params.families.empty()) throw InputError("collection protocol: families is empty");
  return params.families[trial % params.families.size()];
}

std::size_t PrimitiveStrategyParams::configurationCount() const noexcept {
  return kinds.size() * heights.size() * yaws_deg.size() * kTripods;
}

PrimitiveConfiguration primitiveConfiguration(const PrimitiveStrategyParams& params,
                                              std::size_t trial) {
  const std::size_t count = params.configurationCount();
  if (count == 0) throw InputError("collection protocol: the primitive sweep is empty");
  PrimitiveConfiguration c;
  c.sweep = trial / count;
  std::size_t rest = trial % count;
  c.tripod = static_cast<int>(rest % kTripods);
  rest /= kTripods;
  c.yaw_deg = params.yaws_deg[rest % params.yaws_deg.size()];
  rest /= params.yaws_deg.size();
  c.height = params.heights[rest % params.heights.size()];
  rest /= params.heights.size();
  c.kind = params.kinds[rest];
  return c;
}

std::size_t CollectionProtocol::trialCount() const noexcept {
  if (trials > 0) return trials;
  switch (strategy) {
    case CollectionStrategy::kRandom:
      return kDefaultRandomTrials;
    case CollectionStrategy::kPrimitives:
      return primitives.configurationCount();
    case CollectionStrategy::kFamilies:
      return kDefaultTrialsPerFamily * families.families.size();
  }
  return 0;
}

void CollectionProtocol::validate() const {
  planner.validate();
  require(!policy || strategy == CollectionStrategy::kFamilies,
          "a policy model chooses the footholds of the families strategy only");
  if (gait) {
    gait->validate();
    require(!gait_name.empty() && gait_name != "built-in",
            "a gait other than the built-in one needs a name of its own");
  }
  require(trials <= 10'000'000, "trials " + std::to_string(trials) + " is more than 10^7");
  if (strategy == CollectionStrategy::kRandom) {
    random.rough.validate();
    require(finitePositive(random.distance) && random.distance <= 1.5,
            "random.distance must be in (0, 1.5] m");
    require(finitePositive(random.terrain_size.x()) && finitePositive(random.terrain_size.y()),
            "random.terrain_size must be positive");
  } else if (strategy == CollectionStrategy::kFamilies) {
    const FamilyStrategyParams& f = families;
    require(!f.families.empty(), "families is empty");
    if (const RepeatedItem r = firstRepeat(f.families); r.again < f.families.size()) {
      require(false, "family " + std::string(toString(f.families[r.again])) + " is listed twice");
    }
    require(finitePositive(f.failure_slip) && f.failure_slip <= 100.0,
            "families.failure_slip must be in (0, 100]");
    require(std::isfinite(f.fall_window) && f.fall_window >= 0.0 && f.fall_window <= 10.0,
            "families.fall_window must be in [0, 10] s");
  } else {
    const PrimitiveStrategyParams& p = primitives;
    require(!p.kinds.empty(), "primitives.kinds is empty");
    require(!p.heights.empty(), "primitives.heights is empty");
    require(!p.yaws_deg.empty(), "primitives.yaws_deg is empty");
    for (double h : p.heights) {
      require(std::isfinite(h) && h >= 0.0 && h <= kMaxPrimitiveHeight + 1e-12,
              "primitive height " + std::to_string(h) + " m is outside [0, 0.04]");
    }
    for (double y : p.yaws_deg)
      require(std::isfinite(y), "a primitive yaw is not finite");
    // A repeat would sweep the same primitives twice and weigh them double.
    const auto yaw_in_turn = [](double y) {
      const double r = std::fmod(y, 360.0);
      return r < 0.0 ? r + 360.0 : r;
    };
    if (const RepeatedItem r = firstRepeat(p.heights); r.again < p.heights.size()) {
      require(false, "primitive height " + formatNumber(p.heights[r.again]) + " m is listed twice");
    }
    const auto same_yaw = [&](double a, double b) { return yaw_in_turn(a) == yaw_in_turn(b); };
    if (const RepeatedItem r = firstRepeat(p.yaws_deg, same_yaw); r.again < p.yaws_deg.size()) {
      require(false, "primitive yaws " + formatNumber(p.yaws_deg[r.first]) + " and " +
                         formatNumber(p.yaws_deg[r.again]) + " deg are the same yaw");
    }
    if (const RepeatedItem r = firstRepeat(p.kinds); r.again < p.kinds.size()) {
      require(false,
              "primitive kind " + std::string(toString(p.kinds[r.again])) + " is listed twice");
    }
    require(finitePositive(p.footprint_radius) && p.footprint_radius <= 0.1,
            "primitives.footprint_radius must be in (0, 0.1] m");
    require(finitePositive(p.distance) && p.distance <= 0.5,
            "primitives.distance must be in (0, 0.5] m");
    require(finitePositive(p.terrain_size.x()) && finitePositive(p.terrain_size.y()),
            "primitives.terrain_size must be positive");
  }
}

CollectionProtocol defaultCollectionProtocol(CollectionStrategy strategy, bool quick) {
  CollectionProtocol p;
  p.strategy = strategy;
  if (quick) {
    p.random.distance = 0.4;
    if (strategy == CollectionStrategy::kRandom) p.trials = 24;
    if (strategy == CollectionStrategy::kFamilies) {
      p.trials = kQuickTrialsPerFamily * p.families.families.size();
    }
    p.primitives.heights = {0.0, 0.02, 0.04};
    p.primitives.yaws_deg = {0.0, 90.0, 180.0, 270.0};
  }
  return p;
}

std::string protocolDescription(const CollectionProtocol& protocol) {
  nlohmann::json j;
  j["foothold_version"] = FOOTHOLD_VERSION;
  j["strategy"] = std::string(toString(protocol.strategy));
  j["seed"] = protocol.seed;
  j["trials"] = protocol.trialCount();
  j["planner"] = {{"kind", "random"},
                  {"window", protocol.planner.window},
                  {"certainty",
                   {{"enabled", protocol.planner.certainty.enabled},
                    {"min_certainty", protocol.planner.certainty.min_certainty},
                    {"exclude_inferred", protocol.planner.certainty.exclude_inferred}}}};
  if (protocol.policy) {
    // The model by the digest of its file text: another model, other samples.
    Fnv1a64 hash;
    hash.add(protocol.policy->toJson());
    j["planner"] = {
        {"kind", "learned"}, {"window", protocol.planner.window}, {"model", hash.digest()}};
  }
  // The robot and simulator are the built-in defaults; the gait may not be.
  j["robot"] = "built-in";
  j["gait"] = protocol.gait ? protocol.gait_name : std::string("built-in");
  j["simulation"] = "built-in";
  if (protocol.strategy == CollectionStrategy::kRandom) {
    const RandomStrategyParams& r = protocol.random;
    j["terrain"] = {{"kind", "rough"},
                    {"size_m", {r.terrain_size.x(), r.terrain_size.y()}},
                    {"amplitude_m", r.rough.amplitude},
                    {"feature_length_m", r.rough.feature_length},
                    {"octaves", r.rough.octaves},
                    {"persistence", r.rough.persistence}};
    j["distance_m"] = r.distance;
  } else if (protocol.strategy == CollectionStrategy::kFamilies) {
    const FamilyStrategyParams& f = protocol.families;
    nlohmann::json names = nlohmann::json::array();
    for (TerrainFamily family : f.families)
      names.push_back(std::string(toString(family)));
    j["families"] = {{"families", names},
                     {"path", "each scene's own"},
                     {"failure_slip", f.failure_slip},
                     {"fall_window_s", f.fall_window}};
  } else {
    const PrimitiveStrategyParams& p = protocol.primitives;
    nlohmann::json kinds = nlohmann::json::array();
    for (PrimitiveKind k : p.kinds)
      kinds.push_back(std::string(toString(k)));
    j["primitives"] = {{"kinds", kinds},         {"heights_m", p.heights},
                       {"yaws_deg", p.yaws_deg}, {"footprint_radius_m", p.footprint_radius},
                       {"stamp", "add"},         {"configurations", p.configurationCount()}};
    j["terrain"] = {{"kind", "flat"}, {"size_m", {p.terrain_size.x(), p.terrain_size.y()}}};
    j["distance_m"] = p.distance;
  }
  return j.dump();
}

}  // namespace foothold
