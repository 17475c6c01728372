// Support shared by the learning and selection tests: a scratch directory
// per test, a runner for end-to-end runs of the `foothold` tool, and the
// message of an expected InputError.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "foothold/core/error.hpp"
#include "support/scratch_directory.hpp"

namespace foothold::testing {

/// The message of the InputError `f` throws, or "(no InputError)".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

using test_support::ScratchDirectory;

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream out;
  out << file.rdbuf();
  return out.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// Exit code, standard output and standard error of one run of the tool.
struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `foothold <arguments>` (arguments are passed through the shell as
/// written) with its output captured in files of `scratch`.
inline CliRun runCli(const ScratchDirectory& scratch, const std::string& arguments) {
  const auto out_path = scratch / "cli.stdout";
  const auto err_path = scratch / "cli.stderr";
  const std::string command = std::string("'") + FOOTHOLD_CLI_PATH + "' " + arguments + " >'" +
                              out_path.string() + "' 2>'" + err_path.string() + "'";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readText(out_path);
  run.err = readText(err_path);
  return run;
}

}  // namespace foothold::testing
