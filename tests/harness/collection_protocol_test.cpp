// The collection protocols as data: the primitive sweep's order, defaults,
// validation and the canonical description that identifies an experiment.
#include "foothold/harness/collection_protocol.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "foothold/core/error.hpp"
#include "foothold/harness/sample_collector.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

TEST(CollectionProtocol, OneSweepIsSevenPrimitivesFiveHeightsEightYawsTwoTripods) {
  const CollectionProtocol p = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  EXPECT_EQ(p.primitives.configurationCount(), 7u * 5u * 8u * 2u);
  EXPECT_EQ(p.trialCount(), 560u);
  EXPECT_EQ(defaultCollectionProtocol(CollectionStrategy::kRandom).trialCount(), 100u);
  const CollectionProtocol quick = defaultCollectionProtocol(CollectionStrategy::kPrimitives, true);
  EXPECT_EQ(quick.trialCount(), 7u * 3u * 4u * 2u);
}

TEST(CollectionProtocol, ConfigurationsRunTripodFastestAndKindSlowest) {
  const PrimitiveStrategyParams p;
  const PrimitiveConfiguration first = primitiveConfiguration(p, 0);
  EXPECT_EQ(first.kind, PrimitiveKind::kFlat);
  EXPECT_EQ(first.height, 0.0);
  EXPECT_EQ(first.yaw_deg, 0.0);
  EXPECT_EQ(first.tripod, 0);
  EXPECT_EQ(primitiveConfiguration(p, 1).tripod, 1);
  EXPECT_EQ(primitiveConfiguration(p, 2).yaw_deg, 45.0);
  EXPECT_EQ(primitiveConfiguration(p, 16).height, 0.01);
  EXPECT_EQ(primitiveConfiguration(p, 80).kind, PrimitiveKind::kSlope);
  const PrimitiveConfiguration last = primitiveConfiguration(p, 559);
  EXPECT_EQ(last.kind, PrimitiveKind::kRidge);
  EXPECT_EQ(last.height, 0.04);
  EXPECT_EQ(last.yaw_deg, 315.0);
  EXPECT_EQ(last.tripod, 1);
  EXPECT_EQ(last.sweep, 0u);
  // Past one sweep, the sweep repeats.
  const PrimitiveConfiguration again = primitiveConfiguration(p, 560 + 81);
  EXPECT_EQ(again.sweep, 1u);
  EXPECT_EQ(again.kind, PrimitiveKind::kSlope);
  EXPECT_EQ(again.tripod, 1);
}

TEST(CollectionProtocol, RefusesOutOfRangeValues) {
  CollectionProtocol p = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  p.primitives.heights = {0.05};
  EXPECT_THROW(p.validate(), InputError);
  p = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  p.primitives.kinds.clear();
  EXPECT_THROW(p.validate(), InputError);
  p = defaultCollectionProtocol(CollectionStrategy::kRandom);
  p.random.distance = 0.0;
  EXPECT_THROW(p.validate(), InputError);
  p.random.distance = 0.3;
  p.random.rough.amplitude = -1.0;
  EXPECT_THROW(p.validate(), InputError);
  EXPECT_THROW((void)parseCollectionStrategy("grid"), InputError);
  EXPECT_EQ(parseCollectionStrategy("primitives"), CollectionStrategy::kPrimitives);
}

TEST(CollectionProtocol, DescriptionIdentifiesTheExperiment) {
  CollectionProtocol a = defaultCollectionProtocol(CollectionStrategy::kRandom);
  CollectionProtocol b = a;
  EXPECT_EQ(protocolDescription(a), protocolDescription(b));
  b.seed = 2;
  EXPECT_NE(protocolDescription(a), protocolDescription(b));
  b = a;
  b.random.distance = 0.4;
  EXPECT_NE(protocolDescription(a), protocolDescription(b));
  const nlohmann::json j = nlohmann::json::parse(protocolDescription(a));
  EXPECT_EQ(j.at("strategy"), "random");
  EXPECT_EQ(j.at("trials"), 100);
  EXPECT_EQ(j.at("seed"), 1);
  // trials = 0 means the default count: the same experiment as asking for it.
  b = a;
  b.trials = 100;
  EXPECT_EQ(protocolDescription(a), protocolDescription(b));
}

// A policy model is part of the experiment: another model, other samples.
TEST(CollectionProtocol, APolicyModelIsNamedByItsDigestAndOnlyForFamilies) {
  SlipDataset data;
  data.input_names = {"slope"};
  for (int r = 0; r < 40; ++r) {
    data.inputs.push_back(0.01 * r);
    data.slip.push_back(0.1 + 0.002 * r);
    data.source_rows.push_back(static_cast<std::size_t>(r));
  }
  SlipModelOptions hinge;
  hinge.knots = 2;
  const auto one = std::make_shared<const SlipModel>(SlipModel::fit(data, hinge));
  hinge.ridge_lambda = 1.0;
  const auto other = std::make_shared<const SlipModel>(SlipModel::fit(data, hinge));

  CollectionProtocol random = defaultCollectionProtocol(CollectionStrategy::kFamilies);
  CollectionProtocol a = random;
  a.policy = one;
  CollectionProtocol b = random;
  b.policy = other;
  EXPECT_NE(protocolDescription(random), protocolDescription(a));
  EXPECT_NE(protocolDescription(a), protocolDescription(b));
  CollectionProtocol a_again = random;
  a_again.policy = std::make_shared<const SlipModel>(*one);
  EXPECT_EQ(protocolDescription(a), protocolDescription(a_again));
  const nlohmann::json j = nlohmann::json::parse(protocolDescription(a));
  EXPECT_EQ(j.at("planner").at("kind"), "learned");
  EXPECT_EQ(j.at("planner").at("model").get<std::string>().rfind("fnv1a64:", 0), 0U);
  EXPECT_EQ(nlohmann::json::parse(protocolDescription(random)).at("planner").at("kind"), "random");
  EXPECT_NO_THROW(a.validate());

  CollectionProtocol primitives = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  primitives.policy = one;
  EXPECT_THROW(primitives.validate(), InputError);
}

// A height, yaw or kind given twice would sweep the same primitives twice.
TEST(CollectionProtocol, PrimitiveSweepValuesAreDistinct) {
  const auto expectError = [](auto change, const std::string& words) {
    testing_support::expectProtocolError(CollectionStrategy::kPrimitives, change, words);
  };
  expectError(
      [](CollectionProtocol& p) {
        p.primitives.heights = {0.0, 0.01, 0.01};
      },
      "height 0.01 m is listed twice");
  expectError(
      [](CollectionProtocol& p) {
        p.primitives.yaws_deg = {0.0, 90.0, 360.0};
      },
      "yaws 0 and 360 deg are the same yaw");
  expectError(
      [](CollectionProtocol& p) {
        p.primitives.yaws_deg = {-90.0, 270.0};
      },
      "the same yaw");
  expectError(
      [](CollectionProtocol& p) {
        p.primitives.kinds = {p.primitives.kinds.front(), p.primitives.kinds.front()};
      },
      "is listed twice");
  CollectionProtocol fine = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  fine.primitives.yaws_deg = {0.0, 45.0, 359.0};
  EXPECT_NO_THROW(fine.validate());
}

// The gait is part of the experiment too: a collection walked with another
// gait is another collection, and its walks use that gait.
TEST(CollectionProtocol, AGaitOtherThanTheBuiltInOneIsNamedAndWalked) {
  const CollectionProtocol builtin = defaultCollectionProtocol(CollectionStrategy::kFamilies);
  EXPECT_EQ(nlohmann::json::parse(protocolDescription(builtin)).at("gait"), "built-in");
  CollectionProtocol steps = builtin;
  steps.gait = GaitParams{};
  steps.gait->pitch_follows_footholds = 1.0;
  steps.gait_name = "fnv1a64:0123456789abcdef";
  EXPECT_NO_THROW(steps.validate());
  EXPECT_EQ(nlohmann::json::parse(protocolDescription(steps)).at("gait"),
            "fnv1a64:0123456789abcdef");
  EXPECT_DOUBLE_EQ(SampleCollector(steps).trialSetup(0).gait.pitch_follows_footholds, 1.0);
  EXPECT_DOUBLE_EQ(SampleCollector(builtin).trialSetup(0).gait.pitch_follows_footholds, 0.0);
  // Unnamed, it could not be told from another gait; out of range, it is no gait.
  CollectionProtocol unnamed = steps;
  unnamed.gait_name.clear();
  EXPECT_THROW(unnamed.validate(), InputError);
  unnamed.gait_name = "built-in";
  EXPECT_THROW(unnamed.validate(), InputError);
  CollectionProtocol bad = steps;
  bad.gait->pitch_follows_footholds = 2.0;
  EXPECT_THROW(bad.validate(), InputError);
}

}  // namespace
}  // namespace foothold
