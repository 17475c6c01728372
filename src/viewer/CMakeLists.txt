# The 3-D viewer and off-screen renderer: the only module that touches
# OpenGL, GLFW, EGL and Dear ImGui (docs/viewer.md). It reads walk
# recordings (foothold::recording) and links neither the simulator nor the
# experiments; nothing depends on it but the CLI.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
foothold_add_module(viewer
  SOURCES rgb_image.cpp orbit_camera.cpp scene_renderer.cpp offscreen_context.cpp
          offscreen_render.cpp run_directory.cpp live_recording.cpp viewer_app.cpp
  DEPENDS foothold::recording foothold::selection foothold::features foothold::grid foothold::core Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::EPOXY PkgConfig::IMGUI glfw PNG::PNG fmt::fmt
          nlohmann_json::nlohmann_json Threads::Threads)
