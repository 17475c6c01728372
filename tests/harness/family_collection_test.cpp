// The families collection strategy: protocol, failure labels, descriptor
// columns, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/harness/collection_protocol.hpp"
#include "foothold/harness/sample_collector.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

std::vector<std::string> splitRow(const std::string& row) {
  std::vector<std::string> fields;
  std::stringstream in(row);
  std::string item;
  while (std::getline(in, item, ','))
    fields.push_back(item);
  return fields;
}

std::size_t columnIndex(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  EXPECT_NE(it, columns.end()) << name;
  return static_cast<std::size_t>(it - columns.begin());
}

TEST(FamilyStrategy, DefaultsCountTenTrialsPerFamilyAndTwoWhenQuick) {
  const CollectionProtocol full = defaultCollectionProtocol(CollectionStrategy::kFamilies);
  EXPECT_EQ(full.trialCount(), 10 * kAllTerrainFamilies.size());
  const CollectionProtocol quick = defaultCollectionProtocol(CollectionStrategy::kFamilies, true);
  EXPECT_EQ(quick.trialCount(), 2 * kAllTerrainFamilies.size());
  EXPECT_EQ(parseCollectionStrategy("families"), CollectionStrategy::kFamilies);
  EXPECT_EQ(toString(CollectionStrategy::kFamilies), "families");
  EXPECT_NE(protocolDescription(full).find("\"failure_slip\":1.0"), std::string::npos);
}

TEST(FamilyStrategy, TrialsCycleThroughTheFamilies) {
  FamilyStrategyParams p;
  p.families = {TerrainFamily::kPits, TerrainFamily::kSlope};
  EXPECT_EQ(familyOfTrial(p, 0), TerrainFamily::kPits);
  EXPECT_EQ(familyOfTrial(p, 1), TerrainFamily::kSlope);
  EXPECT_EQ(familyOfTrial(p, 4), TerrainFamily::kPits);
}

TEST(FamilyStrategy, ValidationNamesTheBadValue) {
  const auto expectError = [](auto change, const std::string& words) {
    testing_support::expectProtocolError(CollectionStrategy::kFamilies, change, words);
  };
  expectError([](CollectionProtocol& p) { p.families.families.clear(); }, "families is empty");
  expectError(
      [](CollectionProtocol& p) {
        p.families.families = {TerrainFamily::kPits, TerrainFamily::kPits};
      },
      "listed twice");
  expectError([](CollectionProtocol& p) { p.families.failure_slip = 0.0; }, "failure_slip");
  expectError([](CollectionProtocol& p) { p.families.fall_window = -1.0; }, "fall_window");
  expectError([](CollectionProtocol& p) { p.families.fall_window = NAN; }, "fall_window");
}

TEST(StanceFailure, ClassifiesNoSupportFallWindowAndNone) {
  WalkResult walk;
  StanceRecord s;
  s.start_time = 3.0;
  EXPECT_EQ(stanceFailure(s, walk, 1.0), "none");
  s.achievable = false;
  EXPECT_EQ(stanceFailure(s, walk, 1.0), "no_support");
  s.achievable = true;
  walk.fell = true;
  walk.fall_time = 3.5;
  EXPECT_EQ(stanceFailure(s, walk, 1.0), "fall");
  EXPECT_EQ(stanceFailure(s, walk, 0.4), "none");  // touched down 0.5 s before
  walk.fall_time = 2.9;                            // the stance began after the fall
  EXPECT_EQ(stanceFailure(s, walk, 1.0), "none");
  walk.fall_time = 3.0;  // the bounds count
  EXPECT_EQ(stanceFailure(s, walk, 0.0), "fall");
}

// Two short scenes of the hardest family: every row has the descriptor
// columns of the cell it landed on, failures carry failure_slip, and a rerun
// gives the same records.
TEST(FamilyCollection, RowsCarryDescriptorsAndFailureLabelsAndRepeat) {
  CollectionProtocol p = defaultCollectionProtocol(CollectionStrategy::kFamilies);
  p.families.families = {TerrainFamily::kStonesDeep, TerrainFamily::kPits};
  p.families.failure_slip = 2.5;
  p.trials = 2;
  p.seed = 3;
  const SampleCollector collector(p);
  const std::vector<std::string>& columns = collector.columns();
  // The descriptors, then the nominal foothold and the height above it.
  constexpr std::size_t kNominalColumns = 3;
  ASSERT_GE(columns.size(), kDescriptorCount + kNominalColumns);
  const std::size_t first_descriptor = columns.size() - kNominalColumns - kDescriptorCount;
  for (std::size_t d = 0; d < kDescriptorCount; ++d) {
    EXPECT_EQ(columns[first_descriptor + d], descriptorNames()[d]);
  }
  const std::size_t nominal_x = columnIndex(columns, "nominal_x");
  EXPECT_EQ(nominal_x, first_descriptor + kDescriptorCount);
  EXPECT_EQ(columns[nominal_x + 1], "nominal_y");
  EXPECT_EQ(columns.back(), kHeightAboveNominal);
  const std::size_t k4 = columnIndex(columns, "K4");
  const std::size_t slip = columnIndex(columns, "slip");
  const std::size_t failure = columnIndex(columns, "failure");
  const std::size_t measured = columnIndex(columns, "measured_slip");
  const std::size_t family = columnIndex(columns, "family");
  const std::size_t tx = columnIndex(columns, "target_x");
  std::size_t rows = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    const TrialSamples a = collector.run(t);
    const TrialSamples b = collector.run(t);
    ASSERT_TRUE(a.error.empty()) << a.error;
    EXPECT_EQ(a.rows, b.rows);
    const HeightGrid terrain = collector.trialSetup(t).terrain;
    for (const std::string& row : a.rows) {
      const std::vector<std::string> f = splitRow(row);
      ASSERT_EQ(f.size(), columns.size());
      EXPECT_EQ(f[family], t == 0 ? "stones-deep" : "pits");
      if (f[failure] == "none") {
        EXPECT_EQ(f[slip], f[measured]);
      } else {
        EXPECT_TRUE(f[failure] == "no_support" || f[failure] == "fall") << f[failure];
        EXPECT_EQ(*parseNumber(f[slip]), 2.5);
      }
      const Eigen::Vector2d xy(*parseNumber(f[tx]), *parseNumber(f[tx + 1]));
      const auto cell = cellContaining(terrain.geometry(), xy);
      ASSERT_TRUE(cell.has_value());
      const DescriptorVector expected = computeDescriptors(terrain, nullptr, *cell);
      for (std::size_t d = 0; d < kDescriptorCount; ++d) {
        const std::string& text = f[first_descriptor + d];
        if (std::isnan(expected[d])) {
          EXPECT_EQ(text, "nan");
        } else {
          EXPECT_EQ(*parseNumber(text), expected[d]) << descriptorNames()[d];
        }
      }
      // The nominal foothold is the one the search was centred on: K4 is
      // the distance to it from the chosen cell's centre (a stance with no
      // support went to the nominal foothold itself, K4 = 0).
      const Eigen::Vector2d nominal(*parseNumber(f[nominal_x]), *parseNumber(f[nominal_x + 1]));
      const auto nominal_cell = cellContaining(terrain.geometry(), nominal);
      ASSERT_TRUE(nominal_cell.has_value());
      EXPECT_NEAR(*parseNumber(f[k4]), coefficientK4(terrain.geometry(), *cell, nominal), 1e-12)
          << row;
      EXPECT_EQ(*parseNumber(f.back()), terrain(*cell) - terrain(*nominal_cell));
      ++rows;
    }
  }
  EXPECT_GT(rows, 10U);
}

}  // namespace
}  // namespace foothold
