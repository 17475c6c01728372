// Draws one instant of a recorded walk with OpenGL 3.3 core: the terrain as
// a lit mesh coloured by height or by one data layer (certainty, K1, K2,
// K3), the last foothold-search window of each leg with its chosen cell,
// the robot's bodies (trunk box, leg capsules, foot spheres), the feet's
// contact points, each finished stance's slip as an arrow and the trunk's
// path. The same renderer serves the window (GLFW) and the off-screen
// images (EGL): it draws into whatever framebuffer is bound.
//
// It needs a current OpenGL 3.3 core context from construction to
// destruction (it owns GL objects). The terrain and its K1..K3 layers are
// built once; the frames, stances and searches are read from the recording
// passed to draw(), which may have grown since (the live viewer).
#pragma once

#include <array>
#include <memory>
#include <string_view>

#include "foothold/recording/walk_recording.hpp"
#include "foothold/viewer/orbit_camera.hpp"

namespace foothold {

/// What colours the terrain.
enum class ColourLayer { kHeight, kCertainty, kK1, kK2, kK3 };
inline constexpr std::array<ColourLayer, 5> kColourLayers = {
    ColourLayer::kHeight, ColourLayer::kCertainty, ColourLayer::kK1, ColourLayer::kK2,
    ColourLayer::kK3};
/// "height", "certainty", "K1", "K2", "K3".
[[nodiscard]] std::string_view toString(ColourLayer layer) noexcept;
/// Parses those names; InputError otherwise.
[[nodiscard]] ColourLayer parseColourLayer(std::string_view text);

/// Which parts of the scene are drawn.
struct SceneLayers {
  ColourLayer colour = ColourLayer::kHeight;
  bool robot = true;
  bool q_windows = true;    ///< last search window of each leg, chosen cell in white
  bool contacts = true;     ///< contact points of the feet now
  bool slip_arrows = true;  ///< first → last contact of each finished stance
  bool trunk_path = true;   ///< the trunk's path so far, on the ground
  /// Slip arrows are drawn this many times longer than the slip (slips are
  /// millimetres; 1 draws them true to scale).
  double slip_arrow_scale = 5.0;
};

/// The recorded state at `time`, interpolated between frames (positions
/// linearly, orientations by slerp); contacts from the frame at or before.
[[nodiscard]] RecordedFrame interpolateFrame(const WalkRecording& recording, double time);

class SceneRenderer {
 public:
  /// Builds the terrain mesh and its colour layers (K1..K3 with a vertical
  /// foot direction); the context must be current.
  explicit SceneRenderer(const WalkRecording& recording);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// False for certainty when the run has no sensor map.
  [[nodiscard]] bool hasLayer(ColourLayer layer) const noexcept;

  /// Clears and draws the scene at `time` into the bound framebuffer's
  /// (0, 0, width, height) viewport.
  void draw(const WalkRecording& recording, double time, const OrbitCamera& camera,
            const SceneLayers& layers, int width_px, int height_px);

 private:
  // The GL objects of the scene: shaders, the terrain in chunks and the
  // per-frame overlay buffers; defined where GL is included, so that this
  // header needs no GL.
  struct GpuScene;
  std::unique_ptr<GpuScene> gpu_;
};

}  // namespace foothold
