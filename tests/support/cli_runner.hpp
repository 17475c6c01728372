// Running the built `foothold` tool from a test: one place for the pipe,
// the exit status and the captured output, so every CLI test checks the
// tool the same way (FOOTHOLD_CLI_PATH is set by tests/CMakeLists.txt).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace foothold::test_support {

/// Exit status and the combined standard output and error of one run.
struct CliResult {
  int exit_code = -1;  ///< -1 when the tool did not exit normally
  std::string output;  ///< stdout and stderr, interleaved
};

/// Environment prefix for commands that draw with OpenGL (view, render, and
/// scenario/reproduce, which add 3-D pictures): Mesa's software renderer, no
/// GPU. In the ASan build LeakSanitizer reports a few hundred bytes that
/// Mesa's driver keeps until exit, from code that is unloaded by then (no
/// stack to suppress by library): leak detection is off for these child
/// processes only; the test programs themselves, and every other command,
/// keep it.
inline std::string renderEnvironment() {
  return "LIBGL_ALWAYS_SOFTWARE=1 EGL_PLATFORM=surfaceless "
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
}

/// Runs a shell command line (append "2>&1" to capture standard error too).
inline CliResult runShell(const std::string& command) {
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    result.output += buffer.data();
  }
  const int status = pclose(pipe);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

/// Runs `<prefix> foothold <arguments>` through the shell (both as written;
/// the prefix may set environment variables or name a wrapper such as
/// xvfb-run).
inline CliResult runCli(const std::string& arguments, const std::string& prefix = "") {
  return runShell(prefix + " " + FOOTHOLD_CLI_PATH + " " + arguments + " 2>&1");
}

/// Starts `foothold <arguments>` in the background, waits until `started`
/// exists (the command's output directory, say), then `delay_s` more, sends
/// it SIGTERM and waits for it: the exit code is the command's, the output
/// is what it printed.
inline CliResult runCliAndTerminate(const std::string& arguments, const std::string& started,
                                    double delay_s) {
  const std::string script = std::string(FOOTHOLD_CLI_PATH) + " " + arguments +
                             " & p=$!; until [ -e '" + started + "' ]; do sleep 0.05; done; " +
                             "sleep " + std::to_string(delay_s) +
                             "; kill -TERM $p; wait $p; exit $?";
  std::string quoted;  // the script as one single-quoted shell word
  for (char c : script)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return runShell("sh -c '" + quoted + "' 2>&1");
}

}  // namespace foothold::test_support
