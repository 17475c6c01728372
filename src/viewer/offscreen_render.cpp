#include "foothold/viewer/offscreen_render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

void renderOverview(const WalkRecording& recording, const std::filesystem::path& png, int width,
                    int height) {
  if (recording.frames.empty()) throw InputError("recording: no frames");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const RecordedFrame& f : recording.frames) {
    lo = lo.cwiseMin(f.bodies.trunk.translation());
    hi = hi.cwiseMax(f.bodies.trunk.translation());
  }
  RenderRequest request;
  request.times = {recording.frames.back().time};
  request.width = width;
  request.height = height;
  request.follow = false;
  request.camera.target = 0.5 * (lo + hi);
  request.camera.target.z() = lo.z();
  // The path's horizontal extent plus the robot's, seen under the vertical
  // field of view with room to spare.
  const double extent = (hi - lo).head<2>().norm() + 0.35;
  request.camera.distance = std::max(0.6, 0.5 * extent / std::tan(0.5 * request.camera.fov_y));
  request.camera.pitch = 0.9;  // about 52 degrees above the horizon
  request.camera.yaw = -2.2;   // behind and to the right of +x
  // Render into a scratch directory beside the target, then move the image.
  const std::filesystem::path scratch =
      png.parent_path() / (".render-" + png.filename().string() + ".tmp");
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  std::filesystem::create_directories(scratch, ec);
  if (ec) throw InputError("cannot create directory '" + scratch.string() + "'");
  try {
    const auto files = renderRun(recording, request, scratch);
    std::filesystem::rename(files.front(), png);
  } catch (...) {
    std::filesystem::remove_all(scratch, ec);
    throw;
  }
  std::filesystem::remove_all(scratch, ec);
}

}  // namespace foothold
