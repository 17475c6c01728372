#include "foothold/learning/sample_set.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

const std::vector<CoefficientId> kK1K2K3 = {CoefficientId::kK1, CoefficientId::kK2,
                                            CoefficientId::kK3};

std::string errorOf(const std::string& csv, const std::vector<CoefficientId>& inputs) {
  try {
    (void)sampleSetFromTable(parseCsvTable(csv, "s.csv"), inputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(SampleSet, ReadsColumnsInAnyOrderAndKeepsDescriptiveColumns) {
  const CsvTable t = parseCsvTable(
      "terrain,slip,K4,K3,K2,K1,leg\n"
      "step_edge,0.25,0.01,3.0,0.02,0.005,3\n"
      "flat,0.05,0,3.14159,0,0,1\n",
      "s.csv");
  const SampleSet s = sampleSetFromTable(t, kK1K2K3);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.samples[0].k.k1, 0.005);
  EXPECT_DOUBLE_EQ(s.samples[0].k.k2, 0.02);
  EXPECT_DOUBLE_EQ(s.samples[0].k.k3, 3.0);
  EXPECT_DOUBLE_EQ(s.samples[0].k.k4, 0.01);
  EXPECT_DOUBLE_EQ(s.samples[0].slip, 0.25);
  EXPECT_EQ(s.label_names, (std::vector<std::string>{"terrain", "leg"}));
  EXPECT_EQ(s.labels, (std::vector<std::string>{"step_edge", "3", "flat", "1"}));
}

TEST(SampleSet, UnusedCoefficientsMayBeAbsentOrNan) {
  const SampleSet s = sampleSetFromTable(parseCsvTable("K1,K2,K3,slip\n0.1,0.2,nan,0.3\n", "s.csv"),
                                         {CoefficientId::kK1, CoefficientId::kK2});
  EXPECT_TRUE(std::isnan(s.samples[0].k.k3));
  EXPECT_TRUE(std::isnan(s.samples[0].k.k4));
  EXPECT_DOUBLE_EQ(s.samples[0].k.k2, 0.2);
}

TEST(SampleSet, MissingColumnIsAnError) {
  const std::string no_k3 = errorOf("K1,K2,K4,slip\n0,0,0,0\n", kK1K2K3);
  EXPECT_NE(no_k3.find("missing column 'K3'"), std::string::npos) << no_k3;
  const std::string no_slip = errorOf("K1,K2,K3,K4\n0,0,0,0\n", kK1K2K3);
  EXPECT_NE(no_slip.find("missing column 'slip'"), std::string::npos) << no_slip;
}

TEST(SampleSet, NonNumberAndNanInAUsedInputNameFileAndLine) {
  const std::string text = errorOf("K1,K2,K3,K4,slip\n0,0,3,0,0.1\n0,zero,3,0,0.1\n", kK1K2K3);
  EXPECT_NE(text.find("s.csv:3"), std::string::npos) << text;
  EXPECT_NE(text.find("'K2'"), std::string::npos) << text;
  const std::string nan = errorOf("K1,K2,K3,K4,slip\n0,0,3,0,0.1\n\n0,0,nan,0,0.1\n", kK1K2K3);
  EXPECT_NE(nan.find("s.csv:4"), std::string::npos) << nan;
  EXPECT_NE(nan.find("K3"), std::string::npos) << nan;
  const std::string slip = errorOf("K1,K2,K3,K4,slip\n0,0,3,0,inf\n", kK1K2K3);
  EXPECT_NE(slip.find("s.csv:2"), std::string::npos) << slip;
  // A non-number in an unused K column is still a malformed file.
  const std::string unused = errorOf("K1,K2,K3,K4,slip\n0,0,3,x,0.1\n", kK1K2K3);
  EXPECT_NE(unused.find("s.csv:2"), std::string::npos) << unused;
}

TEST(SampleSet, HeaderOnlyIsAnError) {
  EXPECT_NE(errorOf("K1,K2,K3,K4,slip\n", kK1K2K3).find("no samples"), std::string::npos);
}

TEST(SampleSet, SaveThenLoadIsExact) {
  testing::ScratchDirectory dir;
  const SampleSet original = testing::makeSyntheticSamples(
      50, 0.01, [](const TerrainCoefficients& k) { return 1.0 + k.k1; });
  saveSampleSet(original, dir / "s.csv");
  const SampleSet back = loadSampleSet(dir / "s.csv", parseInputList("K1,K2,K3,K4"));
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t s = 0; s < back.size(); ++s) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.samples[s].k.k3),
              std::bit_cast<std::uint64_t>(original.samples[s].k.k3));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.samples[s].slip),
              std::bit_cast<std::uint64_t>(original.samples[s].slip));
  }
  EXPECT_EQ(back.label_names, original.label_names);
  EXPECT_EQ(back.labels, original.labels);
}

TEST(SampleSet, SaveRejectsMismatchedOrCommaLabels) {
  testing::ScratchDirectory dir;
  SampleSet s;
  s.samples = {{{0, 0, 0, 0}, 0.1}};
  s.label_names = {"terrain"};
  EXPECT_THROW(saveSampleSet(s, dir / "s.csv"), InputError);
  s.labels = {"a,b"};
  EXPECT_THROW(saveSampleSet(s, dir / "s.csv"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "s.csv"));
}

}  // namespace
}  // namespace foothold
