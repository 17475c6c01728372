// A one-line progress display for long experiment runs.
//
// On a terminal, a run of many trials shows "label: done/total trials,
// <extra>, <rate>/s, ETA m:ss" on one line rewritten in place (carriage
// return), at most a few times a second; off a terminal (CI logs, pipes) it
// stays silent, since a log full of progress lines helps nobody. The caller
// decides which (isatty) and passes the stream, so the library never writes
// to a console of its own accord.
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace foothold {

class ProgressLine {
 public:
  /// `out` nullptr = silent. `label` starts the line ("collect random").
  ProgressLine(std::ostream* out, std::string label);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Ends the line if anything was shown.
  ~ProgressLine();

  /// Shows the state: `done` of `total` items, of which `skipped` needed no
  /// work (resumed) and do not count towards the rate; `extra` is appended
  /// ("1234 samples"). Redraws at most every 0.2 s unless done == total.
  void update(std::size_t done, std::size_t total, std::size_t skipped = 0,
              std::string_view extra = {});
  /// Ends the line (a line break) if anything was shown.
  void finish();

 private:
  std::ostream* out_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  std::size_t width_ = 0;
  bool shown_ = false;
};

/// "m:ss" (or "h:mm:ss") for a duration [s]; "?" when not finite or negative.
[[nodiscard]] std::string formatDuration(double seconds);

}  // namespace foothold
