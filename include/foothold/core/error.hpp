// Error types shared by every foothold module.
//
// foothold reports bad input (malformed files, out-of-range parameters, too
// few samples) with InputError, whose message names the offending value, and
// a simulation that diverged with SimulationError. The command-line tool maps
// them to distinct exit codes, so a script can tell a user mistake from a
// numerical failure. Nothing in the library prints; it throws.
#pragma once

#include <stdexcept>
#include <string>

namespace foothold {

/// Invalid input from a user or a file: the message says what and where.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A physics simulation produced non-finite or exploding state.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foothold
