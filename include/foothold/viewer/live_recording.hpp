// The hand-over between a walk running in a worker thread and the viewer
// showing it live (`foothold walk --view`). The walk's thread publishes the
// recording as it grows (WalkSetup::on_recording_frame); the viewer's
// thread copies what is new into its own recording once per drawn frame.
// Only the new frames, stances and searches are copied, under one mutex.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "foothold/recording/walk_recording.hpp"

namespace foothold {

class LiveRecording {
 public:
  /// Walk thread: takes the new part of `growing` (the header the first time).
  void publish(const WalkRecording& growing);
  /// Walk thread (or its owner): the walk has ended; `message` is shown.
  void finish(std::string message);

  /// Viewer thread: appends to `local` what it lacks; true when it changed.
  /// `local` must only be updated through this call.
  bool update(WalkRecording& local);
  /// Viewer thread: a header (terrain, shapes) and at least one frame arrived.
  [[nodiscard]] bool started() const;
  [[nodiscard]] bool finished() const;
  [[nodiscard]] std::string message() const;

  /// Set by the viewer when its window closes: the walk stops pacing itself
  /// to real time and finishes at full speed.
  std::atomic<bool> viewer_closed{false};

 private:
  mutable std::mutex mutex_;
  WalkRecording shared_;
  bool started_ = false;
  bool finished_ = false;
  std::string message_;
};

}  // namespace foothold
