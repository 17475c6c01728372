#include "foothold/viewer/offscreen_render.hpp"

#include <fmt/format.h>

#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/viewer/offscreen_context.hpp"

namespace foothold {

std::vector<double> evenlySpacedTimes(const WalkRecording& recording, int n) {
  if (recording.frames.empty()) throw InputError("recording: no frames");
  if (n < 1) throw InputError("--frames must be >= 1");
  const double t0 = recording.frames.front().time;
  const double t1 = recording.frames.back().time;
  if (n == 1) return {t1};
  std::vector<double> times;
  for (int i = 0; i < n; ++i)
    times.push_back(t0 + (t1 - t0) * i / (n - 1));
  return times;
}

void followTrunk(OrbitCamera& camera, const RecordedFrame& frame) noexcept {
  camera.target = frame.bodies.trunk.translation();
}

std::vector<std::filesystem::path> renderRun(const WalkRecording& recording,
                                             const RenderRequest& request,
                                             const std::filesystem::path& out_dir) {
  if (recording.frames.empty()) throw InputError("recording: no frames");
  if (request.times.empty()) throw InputError("render: no time to draw");
  if (request.width < 16 || request.height < 16 || request.width > 8192 || request.height > 8192) {
    throw InputError("render: --width and --height must be 16..8192 pixels");
  }
  const double t0 = recording.frames.front().time, t1 = recording.frames.back().time;
  for (double t : request.times) {
    if (!(std::isfinite(t) && t >= t0 - 1e-9 && t <= t1 + 1e-9)) {
      throw InputError(
          fmt::format("render: time {} s is outside the recording [{:.3f}, {:.3f}] s", t, t0, t1));
    }
  }
  OffscreenContext context(request.width, request.height, request.samples);
  SceneRenderer renderer(recording);
  std::vector<std::filesystem::path> files;
  for (std::size_t i = 0; i < request.times.size(); ++i) {
    const double t = request.times[i];
    OrbitCamera camera = request.camera;
    if (request.follow) followTrunk(camera, interpolateFrame(recording, t));
    context.bind();
    renderer.draw(recording, t, camera, request.layers, request.width, request.height);
    const std::filesystem::path file = out_dir / fmt::format("frame_{:04d}.png", i);
    savePng(context.read(), file);
    files.push_back(file);
  }
  return files;
}

}  // namespace foothold
