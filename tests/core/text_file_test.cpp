#include "foothold/core/text_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

TEST(TextFile, ReadsEveryByte) {
  const fs::path path =
      fs::temp_directory_path() / ("foothold_text_file_" + std::to_string(::getpid()));
  const std::string content = std::string("a: 1\n\0b: 2\r\n", 13) + std::string(100000, 'x');
  std::ofstream(path, std::ios::binary) << content;
  EXPECT_EQ(readTextFile(path, "test file"), content);
  fs::remove(path);
}

TEST(TextFile, AnEmptyFileIsEmptyText) {
  const fs::path path =
      fs::temp_directory_path() / ("foothold_text_file_empty_" + std::to_string(::getpid()));
  std::ofstream{path};
  EXPECT_EQ(readTextFile(path, "test file"), "");
  fs::remove(path);
}

TEST(TextFile, AMissingFileIsAnInputErrorThatNamesIt) {
  try {
    (void)readTextFile("/nonexistent/gait.yaml", "gait file");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read gait file '/nonexistent/gait.yaml'");
  }
}

TEST(TextFile, ADirectoryIsNotReadAsAnEmptyFile) {
  EXPECT_THROW((void)readTextFile(fs::temp_directory_path(), "map config"), InputError);
}

}  // namespace
}  // namespace foothold
