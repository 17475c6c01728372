#include "foothold/viewer/offscreen_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace foothold {

struct OffscreenContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  int width = 0, height = 0, samples = 0;
  GLuint fbo = 0, colour = 0, depth = 0;       // the (multisampled) target
  GLuint resolve_fbo = 0, resolve_colour = 0;  // single-sample copy to read
  std::string renderer;
  std::vector<std::uint8_t> rgba;  // read-back buffer, reused
};

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("off-screen OpenGL: " + what + " (EGL error 0x" + [] {
    char b[16];
    std::snprintf(b, sizeof b, "%x", static_cast<unsigned>(eglGetError()));
    return std::string(b);
  }() + "); Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) is needed");
}

}  // namespace

OffscreenContext::OffscreenContext(int width_px, int height_px, int samples)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (width_px <= 0 || height_px <= 0 || width_px > 16384 || height_px > 16384) {
    throw std::invalid_argument("off-screen OpenGL: image size must be 1..16384 pixels");
  }
  m.width = width_px;
  m.height = height_px;
  // Surfaceless: no X or Wayland display and no GPU device needed.
  m.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (m.display == EGL_NO_DISPLAY) fail("no surfaceless EGL display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(m.display, &major, &minor)) fail("eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL API in EGL");
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(m.display, config_attributes, &config, 1, &configs);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  m.context = eglCreateContext(m.display, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                               context_attributes);
  if (m.context == EGL_NO_CONTEXT) fail("cannot create an OpenGL 3.3 core context");
  if (!eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, m.context)) {
    fail("cannot make the context current");
  }
  m.renderer = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + " | " +
               reinterpret_cast<const char*>(glGetString(GL_VERSION));

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  m.samples = samples > 1 ? std::min(samples, max_samples) : 0;
  glGenFramebuffers(1, &m.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  glGenRenderbuffers(1, &m.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, m.colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_RGBA8, width_px, height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.colour);
  glGenRenderbuffers(1, &m.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m.depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_DEPTH_COMPONENT24, width_px,
                                   height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("off-screen OpenGL: the framebuffer is incomplete");
  }
  glGenFramebuffers(1, &m.resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m.resolve_fbo);
  glGenRenderbuffers(1, &m.resolve_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, m.resolve_colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            m.resolve_colour);
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
}

OffscreenContext::~OffscreenContext() {
  Impl& m = *impl_;
  if (m.context != EGL_NO_CONTEXT) {
    glDeleteFramebuffers(1, &m.fbo);
    glDeleteFramebuffers(1, &m.resolve_fbo);
    glDeleteRenderbuffers(1, &m.colour);
    glDeleteRenderbuffers(1, &m.depth);
    glDeleteRenderbuffers(1, &m.resolve_colour);
    eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m.display, m.context);
  }
  if (m.display != EGL_NO_DISPLAY) eglTerminate(m.display);
}

int OffscreenContext::width() const noexcept {
  return impl_->width;
}
int OffscreenContext::height() const noexcept {
  return impl_->height;
}
const char* OffscreenContext::rendererName() const noexcept {
  return impl_->renderer.c_str();
}

void OffscreenContext::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
}

void OffscreenContext::finish() {
  glFinish();
}

RgbImage OffscreenContext::read() {
  Impl& m = *impl_;
  if (m.samples > 0) {
    // Resolve the multisampled image into the single-sample copy.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.resolve_fbo);
    glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.resolve_fbo);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  }
  // RGBA is the framebuffer's own layout (Mesa's fast path); RGB is packed here.
  const auto pixels = static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height);
  m.rgba.resize(pixels * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, m.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  RgbImage image;
  image.width = m.width;
  image.height = m.height;
  image.rgb.resize(pixels * 3);
  // Packed and flipped in one pass: GL's first row is the bottom one.
  const auto w = static_cast<std::size_t>(m.width);
  for (std::size_t row = 0; row < static_cast<std::size_t>(m.height); ++row) {
    const std::uint8_t* in = m.rgba.data() + (static_cast<std::size_t>(m.height) - 1 - row) * w * 4;
    std::uint8_t* out = image.rgb.data() + row * w * 3;
    for (std::size_t x = 0; x < w; ++x) {
      out[3 * x] = in[4 * x];
      out[3 * x + 1] = in[4 * x + 1];
      out[3 * x + 2] = in[4 * x + 2];
    }
  }
  return image;
}

}  // namespace foothold
