#include "foothold/viewer/live_recording.hpp"

namespace foothold {
namespace {

template <typename T>
bool appendNew(std::vector<T>& to, const std::vector<T>& from) {
  if (from.size() <= to.size()) return false;
  to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(to.size()), from.end());
  return true;
}

}  // namespace

void LiveRecording::publish(const WalkRecording& growing) {
  const std::lock_guard lock(mutex_);
  if (!started_) {
    shared_.frame_rate = growing.frame_rate;
    shared_.planner = growing.planner;
    shared_.map_source = growing.map_source;
    shared_.shapes = growing.shapes;
    shared_.terrain = growing.terrain;
  }
  appendNew(shared_.frames, growing.frames);
  appendNew(shared_.stances, growing.stances);
  appendNew(shared_.searches, growing.searches);
  if (growing.certainty) shared_.certainty = growing.certainty;
  started_ = !shared_.frames.empty();
}

void LiveRecording::finish(std::string message) {
  const std::lock_guard lock(mutex_);
  finished_ = true;
  message_ = std::move(message);
}

bool LiveRecording::update(WalkRecording& local) {
  const std::lock_guard lock(mutex_);
  if (!started_) return false;
  bool changed = false;
  if (local.frames.empty() && local.terrain.values().empty()) {
    local.frame_rate = shared_.frame_rate;
    local.planner = shared_.planner;
    local.map_source = shared_.map_source;
    local.shapes = shared_.shapes;
    local.terrain = shared_.terrain;
    changed = true;
  }
  changed |= appendNew(local.frames, shared_.frames);
  changed |= appendNew(local.stances, shared_.stances);
  changed |= appendNew(local.searches, shared_.searches);
  return changed;
}

bool LiveRecording::started() const {
  const std::lock_guard lock(mutex_);
  return started_;
}
bool LiveRecording::finished() const {
  const std::lock_guard lock(mutex_);
  return finished_;
}
std::string LiveRecording::message() const {
  const std::lock_guard lock(mutex_);
  return message_;
}

}  // namespace foothold
