// Small functions shared by the subcommands: parsing "x,y" style vectors,
// exit codes, and progress output.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <atomic>
#include <csignal>
#include <string>

namespace foothold::cli {

/// Exit codes of the tool: 0 success, 1 unexpected failure, 2 bad input
/// (arguments, files, parameters), 3 simulation diverged.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2, kExitSimulation = 3 };

/// Validators with the tool's own messages ("must be at least 1, got 0"):
/// counts, worker threads and sizes.
[[nodiscard]] CLI::Validator atLeast(long long minimum);

/// Gives every floating-point option of `app` and of its subcommands
/// (recursively) a check that its value is a finite number: "nan", "inf" and
/// numbers beyond the double range (1e309) are bad input, whatever the option.
/// Call after the options are declared, before parsing.
void requireFiniteNumbers(CLI::App& app);

/// Parses "x,y" (metres or whatever the option documents); throws InputError
/// naming `option` on anything but two finite numbers.
Eigen::Vector2d parseVector2(const std::string& text, const std::string& option);
/// Parses "x,y,z"; throws InputError naming `option` otherwise.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);

/// While alive, SIGINT and SIGTERM raise a flag instead of ending the
/// process, so that a long command stops starting work, keeps what it has
/// (journals) and returns; the previous handlers come back on destruction.
/// One at a time.
class InterruptFlag {
 public:
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  /// The flag, for the library's `stop` options.
  [[nodiscard]] const std::atomic<bool>* flag() const noexcept;
  /// A signal arrived.
  [[nodiscard]] bool raised() const noexcept { return flag()->load(); }

 private:
  using Handler = void (*)(int);
  Handler previous_int_;
  Handler previous_term_;
};

}  // namespace foothold::cli
