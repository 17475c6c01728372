// `foothold render`: images of a recorded walk without a window, through an
// OffscreenContext (EGL, Mesa's software renderer where there is no GPU).
// The camera follows the robot's trunk unless the request fixes it.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "foothold/recording/walk_recording.hpp"
#include "foothold/viewer/orbit_camera.hpp"
#include "foothold/viewer/scene_renderer.hpp"

namespace foothold {

struct RenderRequest {
  std::vector<double> times;  ///< simulated times to draw [s]
  int width = 1280;           ///< [px]
  int height = 720;           ///< [px]
  int samples = 4;            ///< multisampling (0: none)
  SceneLayers layers;
  /// The camera; its target is moved onto the trunk when `follow` is set.
  OrbitCamera camera;
  bool follow = true;
};

/// N times spread evenly from the first to the last frame (N = 1: the last).
[[nodiscard]] std::vector<double> evenlySpacedTimes(const WalkRecording& recording, int n);

/// Points `camera` at the trunk of `frame`.
void followTrunk(OrbitCamera& camera, const RecordedFrame& frame) noexcept;

/// Draws each requested time into OUT/frame_0000.png, frame_0001.png, …
/// (atomically); returns the paths. InputError on a bad request (no times,
/// size out of range, a time outside the recording), std::runtime_error
/// when no OpenGL context can be made.
std::vector<std::filesystem::path> renderRun(const WalkRecording& recording,
                                             const RenderRequest& request,
                                             const std::filesystem::path& out_dir);

/// One picture of a whole walk, for reports: the scene at the last frame
/// seen from above and behind, the camera aimed at the middle of the trunk's
/// path and far enough back to hold all of it (the paper's Fig. 9 in 3-D).
/// Written atomically to `png`; errors as renderRun.
void renderOverview(const WalkRecording& recording, const std::filesystem::path& png,
                    int width = 1280, int height = 720);

}  // namespace foothold
