// Offscreen EGL display: straight-line setup in the kmscube manner, every call checked.
//   1. eglGetPlatformDisplayEXT(SURFACELESS_MESA | DEVICE_EXT)  2. eglInitialize
//   3. eglBindAPI(GLES)  4. eglChooseConfig (any; no surface is created)
//   5. eglCreateContext(ES 3)  6. eglMakeCurrent(no surface, EGL_KHR_surfaceless_context)
//   7. FBO: RGBA8 colour + DEPTH24_STENCIL8 renderbuffers (RGBA8, not RGBA4: see
//      platform-notes §1), checked complete.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <time.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hal/display_offscreen/offscreen_display.hpp"

namespace kiosk::hal {
namespace {

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

Error egl_error(const char* call) {
  return make_error(std::string("offscreen display: ") + call + " failed (EGL error " +
                    hex(static_cast<unsigned>(eglGetError())) + ")");
}

Error gl_error(const char* call, GLenum code) {
  return make_error(std::string("offscreen display: ") + call + " failed (GL error " + hex(code) + ")");
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + 1, name)) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

class OffscreenDisplay final : public Display {
 public:
  OffscreenDisplay(const OffscreenDisplayOptions& options) : options_(options) {}
  ~OffscreenDisplay() override;

  Status open();
  DisplaySize size() const override { return {options_.width_px, options_.height_px}; }
  std::uint32_t framebuffer() const override { return fbo_; }
  Status begin_frame() override;
  Status present() override;
  Status read_pixels(std::span<std::uint8_t> out_rgba) override;
  std::string describe() const override { return description_; }
  DisplayStats presentation_stats() const override { return stats_; }

 private:
  Result<EGLDisplay> get_display();
  Status create_context();
  Status create_framebuffer();

  OffscreenDisplayOptions options_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0;
  GLuint color_rb_ = 0;
  GLuint depth_rb_ = 0;
  std::vector<std::uint8_t> row_scratch_;
  std::string description_;
  DisplayStats stats_;
};

OffscreenDisplay::~OffscreenDisplay() {
  if (display_ == EGL_NO_DISPLAY) return;
  if (context_ != EGL_NO_CONTEXT) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
    if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
    if (color_rb_ != 0) glDeleteRenderbuffers(1, &color_rb_);
    if (depth_rb_ != 0) glDeleteRenderbuffers(1, &depth_rb_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  eglTerminate(display_);
}

Result<EGLDisplay> OffscreenDisplay::get_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) return egl_error("eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)");
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr || !has_extension(client, "EGL_EXT_platform_base"))
    return make_error("offscreen display: EGL_EXT_platform_base is missing (client extensions: " + std::string(client) +
                      ")");
  if (options_.platform == EglPlatform::kSurfaceless) {
    if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
      return make_error("offscreen display: EGL_MESA_platform_surfaceless is missing");
    EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT(SURFACELESS_MESA)");
    return dpy;
  }
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices == nullptr || !has_extension(client, "EGL_EXT_platform_device"))
    return make_error("offscreen display: EGL_EXT_platform_device is missing");
  EGLDeviceEXT device = nullptr;
  EGLint count = 0;
  if (!query_devices(1, &device, &count)) return egl_error("eglQueryDevicesEXT");
  if (count < 1) return make_error("offscreen display: eglQueryDevicesEXT found no device");
  EGLDisplay dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  if (dpy == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT(DEVICE_EXT)");
  return dpy;
}

Status OffscreenDisplay::create_context() {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) return egl_error("eglInitialize");
  const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
    return make_error("offscreen display: EGL_KHR_surfaceless_context is missing");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
  // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which no surfaceless config has.
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display_, config_attribs, &config, 1, &config_count)) return egl_error("eglChooseConfig");
  if (config_count < 1) return make_error("offscreen display: no EGL config with ES3 support");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
  if (context_ == EGL_NO_CONTEXT) return egl_error("eglCreateContext(ES 3.0)");
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return egl_error("eglMakeCurrent(no surface)");
  return {};
}

Status OffscreenDisplay::create_framebuffer() {
  const int w = options_.width_px, h = options_.height_px;
  glGenRenderbuffers(1, &color_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("glRenderbufferStorage(RGBA8)", e);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("glRenderbufferStorage(DEPTH24_STENCIL8)", e);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return make_error("offscreen display: glCheckFramebufferStatus: incomplete (" + hex(status) + ")");
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("glFramebufferRenderbuffer", e);
  return {};
}

Status OffscreenDisplay::open() {
  if (options_.width_px <= 0 || options_.height_px <= 0 || options_.width_px > 8192 || options_.height_px > 8192)
    return make_error("offscreen display: size " + std::to_string(options_.width_px) + "x" +
                      std::to_string(options_.height_px) + " is outside 1..8192");
  auto dpy = get_display();
  if (!dpy) return dpy.error();
  display_ = *dpy;
  if (Status s = create_context(); !s) return s;
  if (Status s = create_framebuffer(); !s) return s;
  row_scratch_.resize(static_cast<std::size_t>(options_.width_px) * 4);
  auto str = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  description_ = str(GL_RENDERER) + " / " + str(GL_VERSION) + " / " +
                 (options_.platform == EglPlatform::kSurfaceless ? "surfaceless" : "device");
  return {};
}

Status OffscreenDisplay::begin_frame() {
  // Re-binding an already current context is not free on Mesa; only do it when needed.
  if (eglGetCurrentContext() != context_ && !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return egl_error("eglMakeCurrent");
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, options_.width_px, options_.height_px);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("glBindFramebuffer", e);
  return {};
}

Status OffscreenDisplay::present() {
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("frame (at glFinish)", e);
  // The FBO is this backend's screen: a finished frame is a shown one.
  ++stats_.frames_presented;
  ++stats_.frames_shown;
  stats_.on_screen = true;
  if (stats_.first_shown_ns < 0) {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    stats_.first_shown_ns = static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }
  return {};
}

Status OffscreenDisplay::read_pixels(std::span<std::uint8_t> out_rgba) {
  const std::size_t w = options_.width_px, h = options_.height_px, row = w * 4;
  if (out_rgba.size() != row * h)
    return make_error("offscreen display: read_pixels: buffer has " + std::to_string(out_rgba.size()) +
                      " bytes, frame needs " + std::to_string(row * h));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, options_.width_px, options_.height_px, GL_RGBA, GL_UNSIGNED_BYTE, out_rgba.data());
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("glReadPixels", e);
  for (std::size_t y = 0; y < h / 2; ++y) {  // GL rows are bottom-up; ours are top-down
    std::uint8_t* a = out_rgba.data() + y * row;
    std::uint8_t* b = out_rgba.data() + (h - 1 - y) * row;
    std::memcpy(row_scratch_.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, row_scratch_.data(), row);
  }
  return {};
}

}  // namespace

Result<std::unique_ptr<Display>> open_offscreen_display(const OffscreenDisplayOptions& options) {
  auto display = std::make_unique<OffscreenDisplay>(options);
  if (Status s = display->open(); !s) return s.error();
  return std::unique_ptr<Display>(std::move(display));
}

}  // namespace kiosk::hal
