// `foothold view`: the interactive 3-D viewer replaying a recorded walk
// (GLFW window, OpenGL 3.3 core, Dear ImGui panel). See docs/viewer.md.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/viewer/run_directory.hpp"
#include "foothold/viewer/viewer_app.hpp"

namespace foothold::cli {
namespace {

struct ViewOptions {
  std::string run_dir;
  std::string screenshot;
  int after_frames = 30;
  int width = 1280;
  int height = 800;
  double speed = 1.0;
  int samples = 4;
  std::string layer = "height";
  double time = 0.0;
  CLI::Option* time_option = nullptr;
};

}  // namespace

void addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand(
      "view",
      "Replay a recorded walk (a `foothold walk --out` directory) in a 3-D window: terrain and "
      "its layers, the robot, contacts, slips, foothold windows. Mouse: drag to orbit, right-drag "
      "to pan, wheel to zoom; space plays/pauses. See docs/viewer.md.");
  sub->add_option("run_dir", o->run_dir, "Run directory with recording.bin.gz and summary.json.")
      ->required();
  sub->add_option("--screenshot", o->screenshot,
                  "Save the window's image (PNG) after --after-frames frames and exit.");
  sub->add_option("--after-frames", o->after_frames,
                  "Frames to draw before the screenshot (default 30).")
      ->check(atLeast(1));
  sub->add_option("--width", o->width, "Window width [px] (default 1280).")
      ->check(CLI::Range(64, 8192));
  sub->add_option("--height", o->height, "Window height [px] (default 800).")
      ->check(CLI::Range(64, 8192));
  sub->add_option("--speed", o->speed, "Playback speed, simulated s per wall s (default 1).")
      ->check(CLI::Range(0.01, 100.0));
  sub->add_option("--samples", o->samples,
                  "Multisampling per pixel, 0 = none (default 4; 0 is ~2x faster in software).")
      ->check(CLI::Range(0, 16));
  sub->add_option("--layer", o->layer,
                  "Terrain colour: height, certainty, K1, K2, K3 (default height).");
  o->time_option = sub->add_option("--time", o->time, "Start at this simulated time [s].");
  sub->callback([o] {
    const RunDirectory run = loadRunDirectory(o->run_dir);
    ViewerOptions options;
    options.width = o->width;
    options.height = o->height;
    options.speed = o->speed;
    options.samples = o->samples;
    options.layers.colour = parseColourLayer(o->layer);
    options.after_frames = o->after_frames;
    if (!o->screenshot.empty()) options.screenshot = std::filesystem::path(o->screenshot);
    if (o->time_option->count() > 0) options.start_time = o->time;
    runViewer(run, options);
    if (options.screenshot) std::cout << "view: screenshot -> " << o->screenshot << '\n';
  });
}

}  // namespace foothold::cli
