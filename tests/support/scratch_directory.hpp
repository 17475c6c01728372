// A scratch directory per test: one place for the temporary files a test
// writes, named after the running test (suite, name and process id, so
// parallel ctest runs never share one) and removed when the test ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace foothold::test_support {

/// A fresh directory under the system temp dir, removed at destruction.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "x" + std::string.
    std::string name = "foothold-";
    if (info != nullptr) {
      name.append(info->test_suite_name()).append("-").append(info->name());
    }
    name.append("-").append(std::to_string(::getpid()));
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

/// A test fixture whose every test gets a fresh scratch directory `dir_`.
class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.emplace();
    dir_ = scratch_->path();
  }
  void TearDown() override { scratch_.reset(); }

  std::filesystem::path dir_;

 private:
  std::optional<ScratchDirectory> scratch_;
};

}  // namespace foothold::test_support
