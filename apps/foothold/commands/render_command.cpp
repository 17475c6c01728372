// `foothold render`: PNG images of a recorded walk without a window
// (off-screen OpenGL through EGL; Mesa's software renderer where there is
// no GPU). See docs/viewer.md.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/viewer/offscreen_render.hpp"
#include "foothold/viewer/run_directory.hpp"

namespace foothold::cli {
namespace {

struct RenderOptions {
  std::string run_dir;
  double time = 0.0;
  int frames = 0;
  std::string out;
  int width = 1280;
  int height = 720;
  int samples = 4;
  std::string layer = "height";
  bool no_overlays = false;
  double distance = 0.6;
  double yaw_deg = -126.0;
  double pitch_deg = 31.5;
  CLI::Option* time_option = nullptr;
  CLI::Option* frames_option = nullptr;
};

void runRenderCommand(const RenderOptions& o) {
  const RunDirectory run = loadRunDirectory(o.run_dir);
  RenderRequest request;
  request.times = o.time_option->count() > 0 ? std::vector<double>{o.time}
                                             : evenlySpacedTimes(run.recording, o.frames);
  request.width = o.width;
  request.height = o.height;
  request.samples = o.samples;
  request.layers.colour = parseColourLayer(o.layer);
  if (request.layers.colour == ColourLayer::kCertainty && !run.recording.certainty) {
    throw InputError(
        "--layer certainty: the run has no sensor map (walk with --map-source sensor)");
  }
  if (o.no_overlays) {
    request.layers.q_windows = request.layers.contacts = request.layers.slip_arrows =
        request.layers.trunk_path = false;
  }
  if (!(o.distance > 0.0)) throw InputError("--distance must be > 0");
  request.camera.distance = o.distance;
  request.camera.yaw = o.yaw_deg * std::numbers::pi / 180.0;
  request.camera.pitch = o.pitch_deg * std::numbers::pi / 180.0;
  const std::filesystem::path dir(o.out);
  createDirectories(dir, "--out");
  const auto files = renderRun(run.recording, request, dir);
  std::cout << fmt::format("render: {} image{} of {} x {} px from {} ({} frames, {:.2f} s) -> {}\n",
                           files.size(), files.size() == 1 ? "" : "s", o.width, o.height, o.run_dir,
                           run.recording.frames.size(), run.recording.frames.back().time, o.out);
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Draw a recorded walk (a `foothold walk --out` directory) into PNG images without a window: "
      "off-screen OpenGL through EGL, Mesa's software renderer when there is no GPU. Writes "
      "OUT/frame_0000.png, ... See docs/viewer.md.");
  sub->add_option("run_dir", o->run_dir, "Run directory with recording.bin.gz and summary.json.")
      ->required();
  o->time_option = sub->add_option("--time", o->time, "Draw the scene at this simulated time [s].");
  o->frames_option =
      sub->add_option("--frames", o->frames, "Draw N images spread evenly over the run.")
          ->check(atLeast(1));
  o->time_option->excludes(o->frames_option);
  sub->add_option("--out", o->out, "Output directory (created if missing).")->required();
  sub->add_option("--width", o->width, "Image width [px] (default 1280).");
  sub->add_option("--height", o->height, "Image height [px] (default 720).");
  sub->add_option("--samples", o->samples, "Multisampling per pixel, 0 = none (default 4).")
      ->check(CLI::Range(0, 16));
  sub->add_option("--layer", o->layer,
                  "Terrain colour: height, certainty, K1, K2, K3 (default height).");
  sub->add_flag("--no-overlays", o->no_overlays,
                "Draw terrain and robot only (no Q windows, contacts, slip arrows, path).");
  sub->add_option("--distance", o->distance, "Camera distance from the trunk [m] (default 0.6).");
  sub->add_option("--yaw-deg", o->yaw_deg,
                  "Camera azimuth around the trunk from +x [deg] (default -126: behind, right).");
  sub->add_option("--pitch-deg", o->pitch_deg, "Camera elevation [deg] (default 31.5).");
  sub->callback([o] {
    if (o->time_option->count() == 0 && o->frames_option->count() == 0) {
      throw InputError("render: give --time T or --frames N");
    }
    runRenderCommand(*o);
  });
}

}  // namespace foothold::cli
