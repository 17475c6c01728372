#include "foothold/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("foothold_atomic_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesContent) {
  const fs::path dir = freshDirectory("writes");
  writeFileAtomically(dir / "a.txt", std::string_view("hello\n"));
  EXPECT_EQ(readAll(dir / "a.txt"), "hello\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = freshDirectory("fails");
  writeFileAtomically(dir / "r.csv", std::string_view("old\n"));
  EXPECT_THROW(writeFileAtomically(dir / "r.csv",
                                   [](std::ostream& out) {
                                     out << "half a res";
                                     throw std::runtime_error("simulated crash");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readAll(dir / "r.csv"), "old\n");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir))
    ++files;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingDirectoryIsAnInputError) {
  const fs::path dir = freshDirectory("missing");
  EXPECT_THROW(writeFileAtomically(dir / "no" / "x.txt", std::string_view("x")), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace foothold
