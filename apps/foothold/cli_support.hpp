// Small functions shared by the subcommands: parsing "x,y" style vectors,
// exit codes, and progress output.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <atomic>
#include <csignal>
#include <string>
#include <vector>

#include "foothold/core/number_list.hpp"
#include "foothold/grid/grid.hpp"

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

/// The items of a comma-separated option value, each trimmed of spaces;
/// InputError naming `option` on an empty item ("a,,b").
[[nodiscard]] std::vector<std::string> splitList(const std::string& text,
                                                 const std::string& option);

// "x,y" and "x,y,z" options: parseVector2 / parseVector3 of
// foothold/core/number_list.hpp, with the option's name in the message.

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
