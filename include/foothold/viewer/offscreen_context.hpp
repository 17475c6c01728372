// An OpenGL 3.3 core context with no window, for `foothold render`, the
// tests and the benchmark: EGL on Mesa's surfaceless platform (no display
// server, no GPU needed: llvmpipe renders on the CPU), drawing into a
// framebuffer object of a given size (multisampled, resolved on read).
#pragma once

#include <memory>

#include "foothold/viewer/rgb_image.hpp"

namespace foothold {

class OffscreenContext {
 public:
  /// Creates the context and makes it current on this thread; a
  /// std::runtime_error says why when EGL or the context is unavailable.
  /// `samples`: multisample count of the framebuffer (0 or 1: none).
  OffscreenContext(int width_px, int height_px, int samples = 4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  [[nodiscard]] int width() const noexcept;
  [[nodiscard]] int height() const noexcept;
  /// Binds the framebuffer to draw into.
  void bind();
  /// Waits until the drawing is done (no read-back).
  void finish();
  /// Waits for the drawing and returns the image (top row first).
  [[nodiscard]] RgbImage read();
  /// "renderer | version" of the GL implementation, e.g. "llvmpipe ... | 4.5 ...".
  [[nodiscard]] const char* rendererName() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold
