#include "foothold/harness/progress_line.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace foothold {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto total = static_cast<long long>(std::llround(seconds));
  char buffer[32];
  if (total >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60,
                  total % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld", total / 60, total % 60);
  }
  return buffer;
}

ProgressLine::ProgressLine(std::ostream* out, std::string label)
    : out_(out), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::update(std::size_t done, std::size_t total, std::size_t skipped,
                          std::string_view extra) {
  if (out_ == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && done < total && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t worked = done > skipped ? done - skipped : 0;
  const double rate = elapsed > 0.0 ? static_cast<double>(worked) / elapsed : 0.0;
  std::string line = label_ + ": " + std::to_string(done) + "/" + std::to_string(total);
  if (!extra.empty()) {
    line += ", ";
    line += extra;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, ", %.2f/s", rate);
  line += buffer;
  line +=
      done >= total
          ? ", elapsed " + formatDuration(elapsed)
          : ", ETA " + formatDuration(rate > 0.0 ? static_cast<double>(total - done) / rate : NAN);
  const std::size_t width = line.size();
  if (width < width_) line.append(width_ - width, ' ');  // clear the rest of a longer line
  width_ = width;
  *out_ << '\r' << line << std::flush;
  shown_ = true;
}

void ProgressLine::finish() {
  if (out_ != nullptr && shown_) *out_ << '\n' << std::flush;
  shown_ = false;
  width_ = 0;
}

}  // namespace foothold
