#include "foothold/core/csv_table.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "foothold/core/error.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(CsvTable, ParsesHeaderAndRowsTrimmingBlanksAndLineEndings) {
  const CsvTable t = parseCsvTable("\xEF\xBB\xBF a , b,c\r\n1, 2 ,x\r\n\n  \n3,4,y\n", "t.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", "2", "x"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"3", "4", "y"}));
  EXPECT_EQ(t.line_numbers, (std::vector<int>{2, 5}));
  EXPECT_EQ(t.where(1), "t.csv:5");
  EXPECT_EQ(t.findColumn("b"), 1u);
  EXPECT_FALSE(t.findColumn("d").has_value());
  EXPECT_DOUBLE_EQ(t.number(1, 1), 4.0);
}

TEST(CsvTable, ReportsFileAndLineOfABadRow) {
  const std::string message = errorOf([] { (void)parseCsvTable("a,b\n1,2\n1,2,3\n", "s.csv"); });
  EXPECT_NE(message.find("s.csv:3"), std::string::npos) << message;
  EXPECT_NE(message.find("3 fields"), std::string::npos) << message;
}

TEST(CsvTable, RejectsEmptyFileDuplicateAndEmptyColumnNames) {
  EXPECT_NE(errorOf([] { (void)parseCsvTable("\n\n", "e.csv"); }).find("empty file"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)parseCsvTable("a,b,a\n", "d.csv"); }).find("'a' twice"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)parseCsvTable("a,,b\n", "n.csv"); }).find("no name"),
            std::string::npos);
}

TEST(CsvTable, NumberNamesColumnAndLineOfANonNumber) {
  const CsvTable t = parseCsvTable("K1,slip\n0.1,0.2\n0.1,abc\n", "x.csv");
  const std::string message = errorOf([&] { (void)t.number(1, 1); });
  EXPECT_NE(message.find("x.csv:3"), std::string::npos) << message;
  EXPECT_NE(message.find("'slip'"), std::string::npos) << message;
  EXPECT_NE(errorOf([&] { (void)t.requireColumn("K2"); }).find("missing column 'K2'"),
            std::string::npos);
}

TEST(ParseNumber, AcceptsWholeNumbersOnly) {
  EXPECT_EQ(parseNumber("1.5"), 1.5);
  EXPECT_EQ(parseNumber(" -2e-3 "), -2e-3);
  EXPECT_EQ(parseNumber("+4"), 4.0);
  EXPECT_TRUE(std::isnan(*parseNumber("nan")));
  EXPECT_EQ(parseNumber("-inf"), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(parseNumber("").has_value());
  EXPECT_FALSE(parseNumber("1.5x").has_value());
  EXPECT_FALSE(parseNumber("abc").has_value());
  EXPECT_FALSE(parseNumber("1 2").has_value());
  EXPECT_FALSE(parseNumber("+-1").has_value());
}

TEST(FormatNumber, RoundTripsBitExactly) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const auto bits = rng();
    const double v = std::bit_cast<double>(bits);
    if (!std::isfinite(v)) continue;
    const auto back = parseNumber(formatNumber(v));
    ASSERT_TRUE(back.has_value()) << formatNumber(v);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(*back), bits) << formatNumber(v);
  }
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(CsvTable, WriteThenReadGivesTheSameTable) {
  testing::ScratchDirectory dir;
  CsvTable t;
  t.header = {"a", "b"};
  t.rows = {{"1", "x"}, {"nan", "y"}};
  writeCsvTable(t, dir / "t.csv");
  const CsvTable back = readCsvTable(dir / "t.csv");
  EXPECT_EQ(back.header, t.header);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_NE(errorOf([&] { (void)readCsvTable(dir / "missing.csv"); }).find("cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace foothold
