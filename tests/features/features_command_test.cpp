// End-to-end test of `foothold features`: a small CSV map in, the CSV table
// out, compared with the library.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class FeaturesCommandTest : public test_support::ScratchTest {
 protected:
  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

  // Runs the CLI with `arguments`; returns its exit status, stdout+stderr in `output`.
  int run(const std::string& arguments, std::string& output) const {
    const fs::path log = dir_ / "log.txt";
    const std::string command = std::string("\"") + FOOTHOLD_CLI_PATH + "\" " + arguments +
                                " > \"" + log.string() + "\" 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    output = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

// A 5 × 6 map: a tilted plane with a bump and one unknown cell.
constexpr int kRows = 5, kCols = 6;
constexpr double kResolution = 0.01;

double mapHeight(int i, int j) {
  return 0.002 * j - 0.001 * i + (i == 2 && j == 3 ? 0.01 : 0.0);
}

std::string mapCsv() {
  std::string csv;
  for (int i = 0; i < kRows; ++i) {
    for (int j = 0; j < kCols; ++j) {
      if (j > 0) csv += ',';
      csv += (i == 3 && j == 1) ? std::string("nan") : std::to_string(mapHeight(i, j));
    }
    csv += '\n';
  }
  return csv;
}

HeightGrid expectedMap(const std::string& csv, Eigen::Vector2d origin) {
  GridGeometry g;
  g.rows = kRows;
  g.cols = kCols;
  g.resolution = kResolution;
  g.origin = origin;
  HeightGrid map(g);
  std::stringstream lines(csv);
  std::string line;
  for (int i = 0; i < kRows && std::getline(lines, line); ++i) {
    std::stringstream fields(line);
    std::string field;
    for (int j = 0; j < kCols && std::getline(fields, field, ','); ++j) {
      map(i, j) = field == "nan" ? std::nan("") : std::stod(field);
    }
  }
  return map;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ','))
      fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

double number(const std::string& field) {
  return field == "nan" ? std::nan("") : std::stod(field);
}

TEST_F(FeaturesCommandTest, WritesEveryCellAndMatchesTheLibrary) {
  const std::string csv = mapCsv();
  const fs::path map = write("map.csv", csv);
  write("map.yaml", "resolution: 0.02\norigin: [5.0, 5.0]\n");  // overridden below
  const fs::path out = dir_ / "features.csv";
  std::string output;
  ASSERT_EQ(run("features --map \"" + map.string() +
                    "\" --resolution 0.01 --origin 0.1,-0.2 --foot-dir 1,0.5,-2 "
                    "--nominal 0.12,-0.18 --out \"" +
                    out.string() + "\"",
                output),
            0)
      << output;

  const HeightGrid expected = expectedMap(csv, {0.1, -0.2});
  CoefficientMaps k;
  computeMapCoefficients(expected, {1, 0.5, -2}, {0.12, -0.18}, k);

  const auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 1u + kRows * kCols);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"i", "j", "x", "y", "z", "K1", "K2", "K3", "K4"}));
  int all_defined = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 9u) << "line " << r;
    const int i = std::stoi(rows[r][0]), j = std::stoi(rows[r][1]);
    EXPECT_EQ(static_cast<int>(r - 1), i * kCols + j);  // row-major order
    const Eigen::Vector2d centre = cellCentre(expected.geometry(), {i, j});
    const std::vector<double> want = {centre.x(), centre.y(), expected(i, j), k.k1(i, j),
                                      k.k2(i, j), k.k3(i, j), k.k4(i, j)};
    bool defined = true;
    for (std::size_t n = 0; n < want.size(); ++n) {
      const double got = number(rows[r][n + 2]);
      if (std::isnan(want[n])) {
        EXPECT_EQ(rows[r][n + 2], "nan") << "cell " << i << "," << j << " column " << n + 2;
      } else {
        EXPECT_EQ(got, want[n]) << "cell " << i << "," << j << " column " << n + 2;
      }
      if (n >= 3) defined = defined && !std::isnan(want[n]);
    }
    all_defined += defined ? 1 : 0;
  }
  // Interior 3 × 4 cells minus those next to the unknown cell (3, 1): (2..3, 1..2) → 8.
  EXPECT_EQ(all_defined, 8);
  EXPECT_NE(output.find("30 in all"), std::string::npos) << output;
  EXPECT_NE(output.find("8 with K1..K4 all defined"), std::string::npos) << output;
}

TEST_F(FeaturesCommandTest, BadInputExitsWithCode2AndWritesNothing) {
  const fs::path map = write("map.csv", mapCsv());
  const fs::path out = dir_ / "features.csv";
  const std::string common = " --nominal 0,0 --out \"" + out.string() + "\"";
  std::string output;
  EXPECT_EQ(run("features --map \"" + map.string() + "\" --foot-dir 0,0,0" + common, output), 2)
      << output;
  EXPECT_NE(output.find("--foot-dir"), std::string::npos) << output;
  EXPECT_EQ(run("features --map \"" + map.string() + "\" --foot-dir 0,0" + common, output), 2);
  EXPECT_EQ(
      run("features --map \"" + map.string() + "\" --foot-dir 0,0,-1 --resolution -1" + common,
          output),
      2)
      << output;
  EXPECT_EQ(
      run("features --map \"" + (dir_ / "missing.csv").string() + "\" --foot-dir 0,0,-1" + common,
          output),
      2);
  const fs::path broken = write("broken.csv", "0,0\n0,x\n");
  EXPECT_EQ(run("features --map \"" + broken.string() + "\" --foot-dir 0,0,-1" + common, output), 2)
      << output;
  EXPECT_EQ(run("features --foot-dir 0,0,-1" + common, output), 2);  // --map missing
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FeaturesCommandTest, DescriptorsAddNamedColumnsThatMatchTheLibrary) {
  const std::string csv = mapCsv();
  const fs::path map = write("map.csv", csv);
  std::string certainty_csv;
  for (int i = 0; i < kRows; ++i) {
    for (int j = 0; j < kCols; ++j) {
      if (j > 0) certainty_csv += ',';
      certainty_csv += std::to_string(i + j);
    }
    certainty_csv += '\n';
  }
  const fs::path certainty_file = write("certainty.csv", certainty_csv);
  const fs::path out = dir_ / "features.csv";
  std::string output;
  ASSERT_EQ(run("features --map \"" + map.string() +
                    "\" --resolution 0.01 --origin 0.1,-0.2 --foot-dir 0,0,-1 --nominal 0,0 "
                    "--descriptors --certainty \"" +
                    certainty_file.string() + "\" --out \"" + out.string() + "\"",
                output),
            0)
      << output;

  const HeightGrid expected = expectedMap(csv, {0.1, -0.2});
  CertaintyGrid certainty(expected.geometry());
  for (int i = 0; i < kRows; ++i)
    for (int j = 0; j < kCols; ++j)
      certainty(i, j) = static_cast<std::uint8_t>(i + j);
  DescriptorWorkspace workspace;
  DescriptorBlock d;
  computeDescriptorMap(expected, &certainty, {}, workspace, d);

  const auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 1u + kRows * kCols);
  ASSERT_EQ(rows[0].size(), 9u + kDescriptorCount);
  for (std::size_t n = 0; n < kDescriptorCount; ++n)
    EXPECT_EQ(rows[0][9 + n], descriptorNames()[n]);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 9u + kDescriptorCount) << "line " << r;
    const int i = std::stoi(rows[r][0]), j = std::stoi(rows[r][1]);
    for (std::size_t n = 0; n < kDescriptorCount; ++n) {
      const double want = d.at(static_cast<Descriptor>(n), i, j);
      if (std::isnan(want)) {
        EXPECT_EQ(rows[r][9 + n], "nan") << "cell " << i << "," << j << " " << rows[0][9 + n];
      } else {
        EXPECT_EQ(number(rows[r][9 + n]), want)
            << "cell " << i << "," << j << " " << rows[0][9 + n];
      }
    }
  }
  // Without --descriptors the table keeps its nine columns, and --certainty alone is refused.
  ASSERT_EQ(run("features --map \"" + map.string() + "\" --foot-dir 0,0,-1 --nominal 0,0 --out \"" +
                    out.string() + "\"",
                output),
            0);
  EXPECT_EQ(readCsv(out)[0].size(), 9u);
  EXPECT_EQ(
      run("features --map \"" + map.string() + "\" --foot-dir 0,0,-1 --nominal 0,0 --certainty \"" +
              certainty_file.string() + "\" --out \"" + out.string() + "\"",
          output),
      2)
      << output;
}

TEST_F(FeaturesCommandTest, HelpStatesUnits) {
  std::string output;
  ASSERT_EQ(run("features --help", output), 0);
  EXPECT_NE(output.find("[m]"), std::string::npos) << output;
  EXPECT_NE(output.find("0,0,-1"), std::string::npos) << output;
}

}  // namespace
}  // namespace foothold
