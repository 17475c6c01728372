// The interactive viewer: a GLFW window with an OpenGL 3.3 core context, the
// SceneRenderer and a Dear ImGui panel (docs/viewer.md). It replays a run
// directory (`foothold view`) or follows a walk live (`foothold walk
// --view`). With a screenshot path it draws `after_frames` frames, saves the
// window's image (panel included) and returns: that is how the tests check
// it under Xvfb.
#pragma once

#include <filesystem>
#include <optional>

#include "foothold/viewer/live_recording.hpp"
#include "foothold/viewer/run_directory.hpp"
#include "foothold/viewer/scene_renderer.hpp"

namespace foothold {

struct ViewerOptions {
  int width = 1280;    ///< window width [px]
  int height = 800;    ///< window height [px]
  double speed = 1.0;  ///< playback speed (simulated seconds per wall second)
  /// Multisampling of the window (0: none; faster under software rendering).
  int samples = 4;
  SceneLayers layers;
  /// Save the window's image here after `after_frames` frames, then close.
  std::optional<std::filesystem::path> screenshot;
  int after_frames = 30;
  /// Start at this simulated time [s] (replay; default: the start, playing).
  std::optional<double> start_time;
};

/// Replays `run` until the window closes. std::runtime_error when no window
/// can be opened (no display: run under xvfb-run, or use `foothold render`).
void runViewer(const RunDirectory& run, const ViewerOptions& options);

/// Shows the walk behind `live` as it grows, then lets the user replay it;
/// sets live.viewer_closed when the window closes.
void runLiveViewer(LiveRecording& live, const ViewerOptions& options);

}  // namespace foothold
