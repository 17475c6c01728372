#include "foothold/terrain/terrain_kind.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/terrain/ground_primitive.hpp"

namespace foothold {
namespace {

TEST(TerrainKind, EveryKindRoundTripsThroughItsName) {
  std::set<std::string> names;
  for (TerrainKind kind : kAllTerrainKinds) {
    const std::string name(toString(kind));
    EXPECT_EQ(parseTerrainKind(name), kind) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), kAllTerrainKinds.size()) << "names must be distinct";
}

TEST(TerrainKind, NamesMatchTheCommandLineSpelling) {
  EXPECT_EQ(parseTerrainKind("step-edge"), TerrainKind::kStepEdge);
  EXPECT_EQ(parseTerrainKind("step-base"), TerrainKind::kStepBase);
  EXPECT_EQ(parseTerrainKind("rocky"), TerrainKind::kRocky);
  EXPECT_EQ(terrainKindNames(),
            "flat, slope, step-edge, step-base, hole, hill, ridge, rough, rocky, stairs");
}

TEST(TerrainKind, UnknownNameIsAnInputErrorListingTheValidOnes) {
  try {
    (void)parseTerrainKind("cliff");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'cliff'"), std::string::npos) << message;
    for (TerrainKind kind : kAllTerrainKinds) {
      EXPECT_NE(message.find(std::string(toString(kind))), std::string::npos) << message;
    }
  }
  EXPECT_THROW((void)parseTerrainKind("Flat"), InputError);
  EXPECT_THROW((void)parseTerrainKind(""), InputError);
}

TEST(TerrainKind, TheSevenPrimitivesMapOntoTerrainKindsAndBack) {
  std::set<TerrainKind> covered;
  for (PrimitiveKind primitive : kGroundPrimitives) {
    const TerrainKind kind = toTerrainKind(primitive);
    ASSERT_TRUE(toPrimitiveKind(kind).has_value());
    EXPECT_EQ(*toPrimitiveKind(kind), primitive);
    EXPECT_EQ(toString(primitive), toString(kind));
    covered.insert(kind);
  }
  EXPECT_EQ(covered.size(), 7u);
  EXPECT_FALSE(toPrimitiveKind(TerrainKind::kRough).has_value());
  EXPECT_FALSE(toPrimitiveKind(TerrainKind::kRocky).has_value());
  EXPECT_FALSE(toPrimitiveKind(TerrainKind::kStairs).has_value());
}

}  // namespace
}  // namespace foothold
