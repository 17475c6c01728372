#include "foothold/learning/coefficient_id.hpp"

#include <gtest/gtest.h>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

TEST(CoefficientId, ParsesListsInOrderCaseInsensitively) {
  EXPECT_EQ(
      parseInputList("K1,K2,K3"),
      (std::vector<CoefficientId>{CoefficientId::kK1, CoefficientId::kK2, CoefficientId::kK3}));
  EXPECT_EQ(parseInputList(" k4 , K2"),
            (std::vector<CoefficientId>{CoefficientId::kK4, CoefficientId::kK2}));
  EXPECT_EQ(formatInputList(parseInputList("K3,K1")), "K3,K1");
}

TEST(CoefficientId, RejectsUnknownRepeatedAndEmpty) {
  EXPECT_THROW((void)parseInputList("K1,K5"), InputError);
  EXPECT_THROW((void)parseInputList("K1,K1"), InputError);
  EXPECT_THROW((void)parseInputList(""), InputError);
  EXPECT_THROW((void)parseInputList("K1,"), InputError);
  EXPECT_THROW((void)parseInput("slip"), InputError);
}

TEST(CoefficientId, PicksValuesOutOfCoefficients) {
  const TerrainCoefficients k{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(inputValue(k, CoefficientId::kK1), 1.0);
  EXPECT_EQ(inputValue(k, CoefficientId::kK2), 2.0);
  EXPECT_EQ(inputValue(k, CoefficientId::kK3), 3.0);
  EXPECT_EQ(inputValue(k, CoefficientId::kK4), 4.0);
  EXPECT_EQ(inputName(CoefficientId::kK3), "K3");
}

}  // namespace
}  // namespace foothold
