#include "foothold/grid/map_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "foothold/core/error.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;
constexpr unsigned kSeed = 7;

class MapIoTest : public test_support::ScratchTest {
 protected:
  fs::path write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

  static HeightGrid randomGrid(int rows, int cols) {
    GridGeometry g;
    g.rows = rows;
    g.cols = cols;
    g.resolution = 0.0075;
    g.origin = {-0.31, 1.7};
    HeightGrid grid(g);
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> z(-0.05, 0.14);
    for (double& v : grid.values())
      v = z(rng);
    grid(0, 1) = std::nan("");
    return grid;
  }

  // Expects loading `path` to throw InputError whose message contains `needle`.
  static void expectLoadError(const fs::path& path, const std::string& needle) {
    try {
      (void)loadHeightGrid(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
};

TEST_F(MapIoTest, CsvRoundTripIsExact) {
  const HeightGrid grid = randomGrid(13, 17);
  const fs::path p = dir_ / "map.csv";
  saveHeightGrid(grid, p);
  EXPECT_TRUE(fs::exists(dir_ / "map.yaml"));
  const HeightGrid back = loadHeightGrid(p);
  ASSERT_TRUE(back.geometry().sameAs(grid.geometry()));
  for (std::size_t k = 0; k < grid.values().size(); ++k) {
    const double a = grid.values()[k], b = back.values()[k];
    if (std::isnan(a)) {
      EXPECT_TRUE(std::isnan(b));
    } else {
      EXPECT_EQ(a, b);  // shortest round-trip formatting: bit-identical
    }
  }
}

TEST_F(MapIoTest, PngRoundTripWithinQuantisation) {
  const HeightGrid grid = randomGrid(21, 9);
  const fs::path p = dir_ / "map.png";
  saveHeightGrid(grid, p);
  const HeightGrid back = loadHeightGrid(p);
  ASSERT_TRUE(back.geometry().sameAs(grid.geometry()));
  const double step = (0.14 + 0.05) / 65534.0;
  for (std::size_t k = 0; k < grid.values().size(); ++k) {
    const double a = grid.values()[k], b = back.values()[k];
    if (std::isnan(a)) {
      EXPECT_TRUE(std::isnan(b));
    } else {
      EXPECT_NEAR(a, b, step);
    }
  }
}

TEST_F(MapIoTest, CsvWithoutSidecarUsesDefaultsOrOptions) {
  const fs::path p = write("plain.csv", "0,1,2\n3,nan,5\n");
  const HeightGrid a = loadHeightGrid(p);
  EXPECT_EQ(a.rows(), 2);
  EXPECT_EQ(a.cols(), 3);
  EXPECT_DOUBLE_EQ(a.resolution(), 0.005);
  EXPECT_DOUBLE_EQ(a(1, 2), 5.0);  // line i is row i
  EXPECT_TRUE(std::isnan(a(1, 1)));
  MapLoadOptions options;
  options.resolution = 0.02;
  options.origin = Eigen::Vector2d(1.0, 2.0);
  const HeightGrid b = loadHeightGrid(p, options);
  EXPECT_DOUBLE_EQ(b.resolution(), 0.02);
  EXPECT_DOUBLE_EQ(b.geometry().origin.y(), 2.0);
}

TEST_F(MapIoTest, ExplicitOptionsOverrideTheSidecar) {
  const fs::path p = write("m.csv", "1,2\n3,4\n");
  write("m.yaml", "resolution: 0.01\norigin: [0.5, 0.25]\n");
  EXPECT_DOUBLE_EQ(loadHeightGrid(p).resolution(), 0.01);
  EXPECT_DOUBLE_EQ(loadHeightGrid(p).geometry().origin.x(), 0.5);
  MapLoadOptions options;
  options.resolution = 0.03;
  EXPECT_DOUBLE_EQ(loadHeightGrid(p, options).resolution(), 0.03);
  EXPECT_DOUBLE_EQ(loadHeightGrid(p, options).geometry().origin.x(), 0.5);
}

TEST_F(MapIoTest, CrLfLinesAndTrailingBlankLinesAreAccepted) {
  const HeightGrid g = loadHeightGrid(write("crlf.csv", "1, 2\r\n3 ,4\r\n\r\n"));
  EXPECT_EQ(g.rows(), 2);
  EXPECT_DOUBLE_EQ(g(1, 0), 3.0);
}

TEST_F(MapIoTest, MalformedCsvFilesGetOneClearMessage) {
  expectLoadError(write("ragged.csv", "1,2,3\n4,5\n"), "ragged");
  expectLoadError(write("word.csv", "1,2\n3,abc\n"), "'abc'");
  expectLoadError(write("empty.csv", ""), "empty");
  expectLoadError(write("blank.csv", "1,2\n\n3,4\n"), "blank line 2");
  expectLoadError(write("inf.csv", "1,inf\n"), "'inf'");
  expectLoadError(write("trailing_comma.csv", "1,2,\n"), "''");
  expectLoadError(dir_ / "missing.csv", "no such file");
  expectLoadError(write("map.txt", "1,2\n"), "unknown extension");
}

TEST_F(MapIoTest, BadSidecarsAreRejected) {
  write("neg.yaml", "resolution: -0.01\norigin: [0, 0]\n");
  expectLoadError(write("neg.csv", "1\n"), "resolution must be positive");
  write("nores.yaml", "origin: [0, 0]\n");
  expectLoadError(write("nores.csv", "1\n"), "resolution: missing required key");
  write("typo.yaml", "resolution: 0.01\norigon: [0, 0]\n");
  expectLoadError(write("typo.csv", "1\n"), "origon: unknown key");
  write("origin.yaml", "resolution: 0.01\norigin: [0]\n");
  expectLoadError(write("origin.csv", "1\n"), "origin: must be a list of 2 numbers");
  // Found by fuzzing (tests/fuzz/corpus/fuzz_map_csv/complex_key): a key
  // that is itself a mapping escaped as a YAML conversion error (exit 1).
  write("complex.yaml", "? esolutiin: 0.01\norigin: [ , 0]\n");
  expectLoadError(write("complex.csv", "0.97947\n"), "every key must be a plain name");
  write("listkey.yaml", "[1, 2]: 0.01\n");
  expectLoadError(write("listkey.csv", "1\n"), "every key must be a plain name");
}

TEST_F(MapIoTest, BrokenPngsAreRejected) {
  const HeightGrid grid = randomGrid(40, 40);
  const fs::path good = dir_ / "good.png";
  saveHeightGrid(grid, good);
  // Truncated: keep the sidecar, cut the image in half.
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write("cut.yaml", "resolution: 0.01\norigin: [0, 0]\nmin_height: 0\nmax_height: 1\n");
  expectLoadError(write("cut.png", bytes.substr(0, bytes.size() / 2)), "truncated");
  write("junk.yaml", "resolution: 0.01\norigin: [0, 0]\nmin_height: 0\nmax_height: 1\n");
  expectLoadError(write("junk.png", "definitely not a png"), "not a PNG");
  // A PNG without a sidecar cannot be given metric heights.
  fs::copy_file(good, dir_ / "lonely.png");
  expectLoadError(dir_ / "lonely.png", "needs a sidecar");
}

TEST_F(MapIoTest, EightBitPngIsRejected) {
  // A minimal 1x1 8-bit grayscale PNG (valid file, wrong bit depth).
  const unsigned char png8[] = {
      0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x3A, 0x7E, 0x9B, 0x55, 0x00, 0x00, 0x00, 0x0A, 0x49, 0x44, 0x41, 0x54, 0x08,
      0xD7, 0x63, 0x60, 0x00, 0x00, 0x00, 0x02, 0x00, 0x01, 0xE2, 0x21, 0xBC, 0x33, 0x00,
      0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
  write("eight.yaml", "resolution: 0.01\norigin: [0, 0]\nmin_height: 0\nmax_height: 1\n");
  const fs::path p =
      write("eight.png", std::string(reinterpret_cast<const char*>(png8), sizeof(png8)));
  expectLoadError(p, "expected 16-bit grayscale, got bit depth 8");
}

TEST_F(MapIoTest, AbsurdPngDimensionsAreRejectedBeforeAllocating) {
  // IHDR claiming 100000 x 100000 pixels; the CRC is computed by libpng's
  // reader only after the size check we care about is reached, so use a
  // correct CRC to reach it.
  std::string png = "\x89PNG\r\n\x1a\n";
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  std::string ihdr = "IHDR" + be32(100000) + be32(100000) + std::string("\x10\x00\x00\x00\x00", 5);
  // CRC-32 of the chunk type and data.
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char ch : ihdr) {
    crc ^= ch;
    for (int k = 0; k < 8; ++k)
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xFFFFFFFFu;
  png += be32(13) + ihdr + be32(crc);
  write("huge.yaml", "resolution: 0.01\norigin: [0, 0]\nmin_height: 0\nmax_height: 1\n");
  expectLoadError(write("huge.png", png), "exceeds the limit");
}

TEST_F(MapIoTest, SavingIntoAMissingDirectoryFailsCleanly) {
  const HeightGrid grid = randomGrid(2, 2);
  EXPECT_THROW(saveHeightGrid(grid, dir_ / "nope" / "m.csv"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "nope"));
}

}  // namespace
}  // namespace foothold
