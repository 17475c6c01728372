#include "foothold/learning/terrain_input.hpp"

#include <gtest/gtest.h>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

TEST(TerrainInput, ParsesListsInOrderCaseInsensitively) {
  EXPECT_EQ(parseInputList("K1,K2,K3"),
            (std::vector<TerrainInput>{TerrainInput::kK1, TerrainInput::kK2, TerrainInput::kK3}));
  EXPECT_EQ(parseInputList(" k4 , K2"),
            (std::vector<TerrainInput>{TerrainInput::kK4, TerrainInput::kK2}));
  EXPECT_EQ(formatInputList(parseInputList("K3,K1")), "K3,K1");
}

TEST(TerrainInput, RejectsUnknownRepeatedAndEmpty) {
  EXPECT_THROW((void)parseInputList("K1,K5"), InputError);
  EXPECT_THROW((void)parseInputList("K1,K1"), InputError);
  EXPECT_THROW((void)parseInputList(""), InputError);
  EXPECT_THROW((void)parseInputList("K1,"), InputError);
  EXPECT_THROW((void)parseInput("slip"), InputError);
}

TEST(TerrainInput, PicksValuesOutOfCoefficients) {
  const TerrainCoefficients k{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(inputValue(k, TerrainInput::kK1), 1.0);
  EXPECT_EQ(inputValue(k, TerrainInput::kK2), 2.0);
  EXPECT_EQ(inputValue(k, TerrainInput::kK3), 3.0);
  EXPECT_EQ(inputValue(k, TerrainInput::kK4), 4.0);
  EXPECT_EQ(inputName(TerrainInput::kK3), "K3");
}

}  // namespace
}  // namespace foothold
