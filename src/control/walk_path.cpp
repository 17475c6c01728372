#include "foothold/control/walk_path.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(std::string_view segment, const std::string& why) {
  throw InputError("path segment '" + std::string(segment) + "': " + why);
}

PathSegment parseSegment(std::string_view segment) {
  const std::size_t space = segment.find_first_of(" \t");
  if (space == std::string_view::npos) {
    fail(segment,
         "expected a verb and a number (forward, back, left, right D in m; turn A in deg)");
  }
  const std::string_view verb = segment.substr(0, space);
  const std::string_view number_text = trim(segment.substr(space));
  double value = 0.0;
  const char* first = number_text.data();
  const char* last = first + number_text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || !std::isfinite(value)) {
    fail(segment, "'" + std::string(number_text) + "' is not a single finite number");
  }
  PathSegment s;
  if (verb == "turn") {
    s.kind = PathSegment::Kind::kTurn;
    s.amount = value * std::numbers::pi / 180.0;
    return s;
  }
  if (value < 0.0) fail(segment, "distance must be >= 0 (use back or right for the other way)");
  if (verb == "forward") {
    s.kind = PathSegment::Kind::kForward;
    s.amount = value;
  } else if (verb == "back") {
    s.kind = PathSegment::Kind::kForward;
    s.amount = -value;
  } else if (verb == "left") {
    s.kind = PathSegment::Kind::kLateral;
    s.amount = value;
  } else if (verb == "right") {
    s.kind = PathSegment::Kind::kLateral;
    s.amount = -value;
  } else {
    fail(segment,
         "unknown verb '" + std::string(verb) + "' (expected forward, back, left, right or turn)");
  }
  return s;
}

std::string describe(const PathSegment& segment) {
  const char* verb = segment.kind == PathSegment::Kind::kForward   ? "forward"
                     : segment.kind == PathSegment::Kind::kLateral ? "lateral"
                                                                   : "turn";
  std::ostringstream out;
  if (segment.kind == PathSegment::Kind::kTurn) {
    out << "the turn of " << segment.amount * 180.0 / std::numbers::pi << " deg";
  } else {
    out << "the " << verb << " segment of " << segment.amount << " m";
  }
  return out.str();
}

std::string formatCount(double count) {
  std::ostringstream out;
  out << std::setprecision(3) << count;
  return out.str();
}

}  // namespace

std::vector<PathSegment> parseWalkPath(std::string_view text) {
  std::vector<PathSegment> path;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view segment = trim(text.substr(start, end - start));
    if (!segment.empty()) path.push_back(parseSegment(segment));
    start = end + 1;
  }
  if (path.empty()) throw InputError("path '" + std::string(text) + "' has no segment");
  return path;
}

std::vector<BodyStep> planBodySteps(const std::vector<PathSegment>& path, const GaitParams& gait) {
  gait.validate();
  std::vector<BodyStep> steps;
  for (const PathSegment& segment : path) {
    double limit = gait.step_length;
    if (segment.kind == PathSegment::Kind::kLateral) limit = gait.lateral_step_length;
    if (segment.kind == PathSegment::Kind::kTurn) limit = gait.turn_step;
    const double magnitude = std::abs(segment.amount);
    if (magnitude == 0.0) continue;
    // The 1e-9 keeps a segment that is an exact multiple of the limit from
    // getting one extra step through rounding.
    const double needed = std::max(1.0, std::ceil(magnitude / limit - 1e-9));
    if (!(needed <= static_cast<double>(kMaxBodySteps - steps.size()))) {
      throw InputError("path: " + describe(segment) + " needs " + formatCount(needed) +
                       " body steps; a path may have at most " + std::to_string(kMaxBodySteps) +
                       " in all");
    }
    const int count = static_cast<int>(needed);
    BodyStep step;
    const double each = segment.amount / count;
    if (segment.kind == PathSegment::Kind::kForward) step.dx = each;
    if (segment.kind == PathSegment::Kind::kLateral) step.dy = each;
    if (segment.kind == PathSegment::Kind::kTurn) step.dyaw = each;
    steps.insert(steps.end(), static_cast<std::size_t>(count), step);
  }
  return steps;
}

double totalTurn(const std::vector<PathSegment>& path) noexcept {
  double turn = 0.0;
  for (const PathSegment& s : path) {
    if (s.kind == PathSegment::Kind::kTurn) turn += s.amount;
  }
  return turn;
}

}  // namespace foothold
