#include "foothold/viewer/viewer_app.hpp"

// The GL loader first: epoxy replaces the system GL header GLFW would include.
#include <epoxy/gl.h>
// clang-format off
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
// clang-format on
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "foothold/core/angles.hpp"
#include "foothold/robot/leg_id.hpp"
#include "foothold/viewer/offscreen_render.hpp"
#include "foothold/viewer/rgb_image.hpp"

namespace foothold {
namespace {

constexpr float kPanelWidth = 340.0f;  // [px]
// The figures of summary.json the panel shows (the file has more).
constexpr std::string_view kSummaryKeys[] = {
    "end",        "distance_m", "heading_error_deg", "max_orientation_error_deg", "mean_slip",
    "total_slip", "stances",    "slip_samples",      "steps_not_achievable",      "sim_time_s",
    "seed"};

// Scroll events arrive through a callback; the loop reads the sum.
double g_scroll = 0.0;
void onScroll(GLFWwindow*, double, double dy) {
  g_scroll += dy;
}

// GLFW and the window, released in the right order.
class Window {
 public:
  Window(int width, int height, int samples) {
    glfwSetErrorCallback([](int, const char* message) { last_error() = message; });
    if (!glfwInit()) {
      throw std::runtime_error("viewer: cannot initialise GLFW (" + last_error() +
                               "); is there a display? Run under `xvfb-run -a`, or use "
                               "`foothold render` for images without a window");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, samples);
    window_ = glfwCreateWindow(width, height, "foothold view", nullptr, nullptr);
    if (window_ == nullptr) {
      glfwTerminate();
      throw std::runtime_error("viewer: cannot open an OpenGL 3.3 core window (" + last_error() +
                               ")");
    }
    glfwMakeContextCurrent(window_);
  }
  ~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* get() const noexcept { return window_; }

 private:
  static std::string& last_error() {
    static std::string message = "no error text";
    return message;
  }
  GLFWwindow* window_ = nullptr;
};

class ImGuiSession {
 public:
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

struct RollPitchYawDeg {
  double roll, pitch, yaw;
};
RollPitchYawDeg anglesOf(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)) * kDegreesPerRadian,
          std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) * kDegreesPerRadian,
          std::atan2(r(1, 0), r(0, 0)) * kDegreesPerRadian};
}

// What the loop shows: a fixed run, or a live one that grows.
struct Source {
  WalkRecording recording;
  const std::vector<std::pair<std::string, std::string>>* summary = nullptr;
  LiveRecording* live = nullptr;
};

RgbImage readWindow(int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  flipRows(image);
  return image;
}

// What the user controls: the view, the layers and the playback.
struct Playback {
  SceneLayers layers;
  OrbitCamera camera;
  bool follow = true;  // the camera follows the trunk
  bool playing = true;
  bool follow_live = false;  // keep the time at the newest frame of a live walk
  double speed = 1.0;
  double time = 0.0;
  double last_x = 0.0, last_y = 0.0;  // the cursor at the previous frame
};

// Live: waits for the walk's first frame (the terrain comes with it).
void waitForLiveStart(GLFWwindow* window, Source& source) {
  while (source.live != nullptr && !source.live->started() && !glfwWindowShouldClose(window)) {
    if (source.live->finished()) throw std::runtime_error("viewer: " + source.live->message());
    glfwPollEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (source.live != nullptr) source.live->update(source.recording);
}

// Mouse: orbit (left drag), pan (right drag or shift + left), zoom (wheel).
void handleMouse(GLFWwindow* window, Playback& p, int fb_h) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  if (!ImGui::GetIO().WantCaptureMouse) {
    const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
    if (right || (left && shift)) {
      p.camera.pan(x - p.last_x, y - p.last_y, fb_h);
      if (x != p.last_x || y != p.last_y) p.follow = false;  // a pan leaves the robot
    } else if (left) {
      p.camera.orbit(x - p.last_x, y - p.last_y);
    }
    if (g_scroll != 0.0) p.camera.zoom(g_scroll);
  }
  g_scroll = 0.0;
  p.last_x = x;
  p.last_y = y;
}

// Keys: space plays and pauses, the arrows step a frame, F follows the robot.
void handleKeys(Playback& p, double frame_period) {
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) p.playing = !p.playing;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) {
    p.playing = false;
    p.follow_live = false;
    p.time += frame_period;
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) {
    p.playing = false;
    p.follow_live = false;
    p.time -= frame_period;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F)) p.follow = !p.follow;
}

void advanceTime(Playback& p, const Source& source, double wall_dt, double t_begin, double t_end) {
  if (p.follow_live) {
    p.time = t_end;
  } else if (p.playing) {
    p.time += wall_dt * p.speed;
    if (p.time >= t_end && (source.live == nullptr || source.live->finished())) p.playing = false;
  }
  p.time = std::clamp(p.time, t_begin, t_end);
}

// The panel's first lines: the time, play and step buttons, speed and time sliders.
void transportPanel(Playback& p, const Source& source, double t_begin, double t_end,
                    double frame_period) {
  ImGui::Text("t = %.3f s of %.3f s", p.time, t_end);
  if (source.live != nullptr) {
    ImGui::TextUnformatted(source.live->finished() ? source.live->message().c_str()
                                                   : "live: the walk is running");
    ImGui::Checkbox("follow the simulation", &p.follow_live);
  }
  if (ImGui::Button(p.playing ? "pause" : "play")) {
    p.playing = !p.playing;
    if (p.playing && p.time >= t_end) p.time = t_begin;
  }
  ImGui::SameLine();
  if (ImGui::Button("<")) {
    p.playing = p.follow_live = false;
    p.time = std::max(t_begin, p.time - frame_period);
  }
  ImGui::SameLine();
  if (ImGui::Button(">")) {
    p.playing = p.follow_live = false;
    p.time = std::min(t_end, p.time + frame_period);
  }
  ImGui::SameLine();
  float speed_f = static_cast<float>(p.speed);
  ImGui::SetNextItemWidth(140);
  if (ImGui::SliderFloat("speed", &speed_f, 0.05f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
    p.speed = speed_f;
  }
  float time_f = static_cast<float>(p.time);
  ImGui::SetNextItemWidth(kPanelWidth - 70);
  if (ImGui::SliderFloat("time", &time_f, static_cast<float>(t_begin), static_cast<float>(t_end),
                         "%.2f s")) {
    p.time = time_f;
    p.follow_live = false;
  }
  ImGui::Checkbox("follow the robot (F)", &p.follow);
}

void layersPanel(SceneLayers& layers, const SceneRenderer& renderer) {
  if (!ImGui::CollapsingHeader("layers", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::string current(toString(layers.colour));
  if (ImGui::BeginCombo("colour", current.c_str())) {
    for (ColourLayer layer : kColourLayers) {
      if (!renderer.hasLayer(layer)) continue;
      const std::string name(toString(layer));
      if (ImGui::Selectable(name.c_str(), layer == layers.colour)) layers.colour = layer;
    }
    ImGui::EndCombo();
  }
  ImGui::Checkbox("robot", &layers.robot);
  ImGui::SameLine();
  ImGui::Checkbox("Q windows", &layers.q_windows);
  ImGui::Checkbox("contacts", &layers.contacts);
  ImGui::SameLine();
  ImGui::Checkbox("slip arrows", &layers.slip_arrows);
  ImGui::SameLine();
  ImGui::Checkbox("path", &layers.trunk_path);
  float scale = static_cast<float>(layers.slip_arrow_scale);
  if (ImGui::SliderFloat("arrow scale", &scale, 1.0f, 20.0f, "%.0fx"))
    layers.slip_arrow_scale = scale;
}

void trunkPanel(const RecordedFrame& frame, const WalkRecording& rec) {
  if (!ImGui::CollapsingHeader("trunk and legs", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Eigen::Vector3d p = frame.bodies.trunk.translation();
  const RollPitchYawDeg a = anglesOf(frame.bodies.trunk.linear());
  ImGui::Text("x %.3f  y %.3f  z %.3f m", p.x(), p.y(), p.z());
  ImGui::Text("roll %.1f  pitch %.1f  yaw %.1f deg", a.roll, a.pitch, a.yaw);
  for (int l = 0; l < kLegCount; ++l) {
    const std::string name(legName(l));
    ImGui::Text("%s %s", name.c_str(),
                frame.contact[static_cast<std::size_t>(l)] ? "stance" : "swing ");
    if (l % 3 != 2) ImGui::SameLine();
  }
  ImGui::Text("planner %s, map %s", rec.planner.c_str(), rec.map_source.c_str());
}

void summaryPanel(const Source& source, double time) {
  if (!ImGui::CollapsingHeader("summary", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // Up to now, from the recording: the figures a live run has too.
  int stances = 0, slips = 0;
  double slip_sum = 0.0;
  for (const RecordedStance& s : source.recording.stances) {
    if (s.end_time > time) continue;
    ++stances;
    if (std::isfinite(s.slip)) {
      slip_sum += s.slip;
      ++slips;
    }
  }
  ImGui::Text("until now: %d stances, mean slip %.4f", stances, slips > 0 ? slip_sum / slips : 0.0);
  if (source.summary == nullptr) return;
  for (const auto& [key, value] : *source.summary) {
    if (std::find(std::begin(kSummaryKeys), std::end(kSummaryKeys), key) !=
        std::end(kSummaryKeys)) {
      ImGui::Text("%s: %s", key.c_str(), value.c_str());
    }
  }
}

void drawPanel(Playback& p, const Source& source, const SceneRenderer& renderer,
               const RecordedFrame& frame, double t_begin, double t_end, double frame_period) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, 0), ImGuiCond_Always);
  ImGui::Begin("foothold", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  transportPanel(p, source, t_begin, t_end, frame_period);
  layersPanel(p.layers, renderer);
  trunkPanel(frame, source.recording);
  summaryPanel(source, p.time);
  ImGui::TextDisabled("drag: orbit, right/shift-drag: pan, wheel: zoom\nspace: play, arrows: step");
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void runLoop(Source& source, const ViewerOptions& options) {
  const bool screenshot = options.screenshot.has_value();
  Window window(options.width, options.height, options.samples);
  glfwSwapInterval(screenshot ? 0 : 1);
  glfwSetScrollCallback(window.get(), onScroll);  // before ImGui, which chains it
  ImGuiSession imgui(window.get());
  waitForLiveStart(window.get(), source);
  if (source.recording.frames.empty()) return;  // closed while waiting

  std::unique_ptr<SceneRenderer> renderer = std::make_unique<SceneRenderer>(source.recording);
  Playback p;
  p.layers = options.layers;
  p.follow_live = source.live != nullptr;
  p.speed = options.speed;
  p.time = options.start_time.value_or(source.recording.frames.front().time);
  int frames_drawn = 0;
  auto last = std::chrono::steady_clock::now();
  glfwGetCursorPos(window.get(), &p.last_x, &p.last_y);

  while (!glfwWindowShouldClose(window.get())) {
    glfwPollEvents();
    if (source.live != nullptr) source.live->update(source.recording);
    const WalkRecording& rec = source.recording;
    const double t_begin = rec.frames.front().time, t_end = rec.frames.back().time;
    const double frame_period = 1.0 / rec.frame_rate;
    const auto now = std::chrono::steady_clock::now();
    const double wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window.get(), &fb_w, &fb_h);
    handleMouse(window.get(), p, fb_h);
    handleKeys(p, frame_period);
    advanceTime(p, source, wall_dt, t_begin, t_end);
    const RecordedFrame frame = interpolateFrame(rec, p.time);
    if (p.follow) followTrunk(p.camera, frame);
    renderer->draw(rec, p.time, p.camera, p.layers, fb_w, fb_h);
    drawPanel(p, source, *renderer, frame, t_begin, t_end, frame_period);
    ++frames_drawn;
    if (screenshot && frames_drawn >= options.after_frames) {
      savePng(readWindow(fb_w, fb_h), *options.screenshot);
      break;
    }
    glfwSwapBuffers(window.get());
  }
  // Release GL objects while the context is still current.
  renderer.reset();
}

}  // namespace

void runViewer(const RunDirectory& run, const ViewerOptions& options) {
  Source source;
  source.recording = run.recording;
  source.summary = &run.summary;
  runLoop(source, options);
}

void runLiveViewer(LiveRecording& live, const ViewerOptions& options) {
  Source source;
  source.live = &live;
  try {
    runLoop(source, options);
  } catch (...) {
    live.viewer_closed = true;
    throw;
  }
  live.viewer_closed = true;
}

}  // namespace foothold
