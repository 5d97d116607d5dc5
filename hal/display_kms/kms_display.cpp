// KmsDisplay: EGL on the GBM platform over DrmKmsIo, the mounting blit, and KmsPresenter.
//   1. DrmKmsIo::open: card, master, output, atomic ids, GBM surface
//   2. eglGetPlatformDisplay(GBM) → config whose native visual is XRGB8888 → ES 3.0 context
//      → window surface on the GBM surface
//   3. rotation/mirror: an FBO of the logical size the renderer draws into, blitted rotated
//   4. present: blit (if any) → KmsPresenter::present (swap, lock, flip)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>
#include <gbm.h>

#include <cstdio>
#include <vector>

#include "hal/display_kms/drm_kms_io.hpp"
#include "hal/display_kms/kms_presenter.hpp"
#include "hal/display_kms/mounting.hpp"
#include "hal/display_kms/mounting_blit.hpp"

namespace kiosk::hal {
namespace {

using kms::DrmKmsIo;
using kms::KmsPresenter;

Error egl_error(const char* call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return make_error(std::string("display kms: ") + call + " failed (EGL error " + code + ")");
}

class KmsDisplayImpl final : public KmsDisplay {
 public:
  explicit KmsDisplayImpl(const KmsDisplayOptions& options) : options_(options) {}
  ~KmsDisplayImpl() override;

  Status open();
  DisplaySize size() const override { return logical_; }
  std::uint32_t framebuffer() const override { return blit_.framebuffer(); }
  Status begin_frame() override;
  Status present() override;
  Status read_pixels(std::span<std::uint8_t> out_rgba) override;
  std::string describe() const override { return description_; }
  KmsStats stats() const override;
  DisplayStats presentation_stats() const override { return presenter_->display_stats(); }
  std::string output_name() const override;

 private:
  Status open_egl();
  EGLConfig choose_config();

  KmsDisplayOptions options_;
  std::unique_ptr<DrmKmsIo> io_;
  std::unique_ptr<KmsPresenter> presenter_;
  kms::MountingBlit blit_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  DisplaySize scanout_{};
  DisplaySize logical_{};
  std::vector<std::uint8_t> scanout_rgba_;
  std::string description_;
};

KmsDisplayImpl::~KmsDisplayImpl() {
  if (presenter_) presenter_->settle();
  if (display_ != EGL_NO_DISPLAY) {
    if (context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(display_, surface_, surface_, context_);
      blit_.destroy();
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  presenter_.reset();
  io_.reset();
}

EGLConfig KmsDisplayImpl::choose_config() {
  const EGLint attribs[] = {EGL_SURFACE_TYPE,
                            EGL_WINDOW_BIT,
                            EGL_RED_SIZE,
                            8,
                            EGL_GREEN_SIZE,
                            8,
                            EGL_BLUE_SIZE,
                            8,
                            EGL_DEPTH_SIZE,
                            24,
                            EGL_STENCIL_SIZE,
                            8,
                            EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_ES3_BIT,
                            EGL_NONE};
  EGLint count = 0;
  if (!eglChooseConfig(display_, attribs, nullptr, 0, &count) || count <= 0) return nullptr;
  std::vector<EGLConfig> configs(static_cast<std::size_t>(count));
  eglChooseConfig(display_, attribs, configs.data(), count, &count);
  for (EGLConfig config : configs) {  // the config whose visual is the surface's format
    EGLint visual = 0;
    if (eglGetConfigAttrib(display_, config, EGL_NATIVE_VISUAL_ID, &visual) &&
        static_cast<std::uint32_t>(visual) == GBM_FORMAT_XRGB8888)
      return config;
  }
  return nullptr;
}

Status KmsDisplayImpl::open_egl() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) return make_error("display kms: eglGetPlatformDisplayEXT is missing");
  display_ = get_platform_display(EGL_PLATFORM_GBM_KHR, io_->gbm(), nullptr);
  if (display_ == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT(GBM)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) return egl_error("eglInitialize(GBM)");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
  EGLConfig config = choose_config();
  if (config == nullptr) return make_error("display kms: no EGL config for an XRGB8888 window with ES 3");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
  if (context_ == EGL_NO_CONTEXT) return egl_error("eglCreateContext(ES 3.0)");
  surface_ = eglCreateWindowSurface(display_, config, reinterpret_cast<EGLNativeWindowType>(io_->surface()), nullptr);
  if (surface_ == EGL_NO_SURFACE) return egl_error("eglCreateWindowSurface(GBM surface)");
  if (!eglMakeCurrent(display_, surface_, surface_, context_)) return egl_error("eglMakeCurrent");
  io_->attach_egl(display_, surface_);
  return {};
}

Status KmsDisplayImpl::open() {
  auto io = DrmKmsIo::open(options_);
  if (!io) return io.error();
  io_ = std::move(*io);
  const kms::OutputChoice& output = io_->initial_output();
  scanout_ = {output.mode.width_px, output.mode.height_px};
  logical_ = kms::logical_size(options_.mounting, scanout_);
  if (Status s = open_egl(); !s) return s;
  if (kms::needs_blit(options_.mounting)) {
    if (Status s = blit_.create(options_.mounting, logical_); !s) return s;
  }
  presenter_ = std::make_unique<KmsPresenter>(
      *io_, output, kms::ModeRequest{options_.width_px, options_.height_px, options_.refresh_hz});
  scanout_rgba_.resize(static_cast<std::size_t>(scanout_.width_px) * scanout_.height_px * 4);
  const auto str = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  description_ = str(GL_RENDERER) + " / " + str(GL_VERSION) + " / gbm " + output_name();
  return {};
}

Status KmsDisplayImpl::begin_frame() {
  if (eglGetCurrentContext() != context_ && !eglMakeCurrent(display_, surface_, surface_, context_))
    return egl_error("eglMakeCurrent");
  glBindFramebuffer(GL_FRAMEBUFFER, blit_.framebuffer());
  glViewport(0, 0, logical_.width_px, logical_.height_px);
  return {};
}

Status KmsDisplayImpl::present() {
  if (blit_.active()) blit_.draw(scanout_);
  // A first frame that could not be shown (the projector unplugged since open, the master
  // taken) is an outage like any later one: READY=1 waits for presentation_stats() to say a
  // frame is on screen, and the modeset is retried as after any outage.
  return presenter_->present();
}

Status KmsDisplayImpl::read_pixels(std::span<std::uint8_t> out_rgba) {
  const std::size_t need = static_cast<std::size_t>(logical_.width_px) * logical_.height_px * 4;
  if (out_rgba.size() != need)
    return make_error("display kms: read_pixels: buffer has " + std::to_string(out_rgba.size()) +
                      " bytes, frame needs " + std::to_string(need));
  presenter_->settle();
  if (Status s = io_->read_buffer(presenter_->on_screen(), scanout_rgba_); !s) return s;
  // The scanout is the mounted image; hand back the logical one (what the renderer drew).
  for (int y = 0; y < scanout_.height_px; ++y)
    for (int x = 0; x < scanout_.width_px; ++x) {
      const kms::Pixel l = kms::logical_pixel_from_scanout(options_.mounting, scanout_, {x, y});
      const std::uint8_t* src = &scanout_rgba_[(static_cast<std::size_t>(y) * scanout_.width_px + x) * 4];
      std::uint8_t* dst = &out_rgba[(static_cast<std::size_t>(l.y_px) * logical_.width_px + l.x_px) * 4];
      for (int c = 0; c < 4; ++c) dst[c] = src[c];
    }
  return {};
}

KmsStats KmsDisplayImpl::stats() const {
  KmsStats s = presenter_->stats();
  s.atomic = io_->atomic();
  return s;
}

std::string KmsDisplayImpl::output_name() const {
  const kms::OutputChoice& o = presenter_ ? presenter_->output() : io_->initial_output();
  std::string name = io_->device().path + " (" + io_->device().driver + ") " + o.connector_name + " " +
                     std::to_string(o.mode.width_px) + "x" + std::to_string(o.mode.height_px) + "@" +
                     std::to_string(o.mode.refresh_hz) + (io_->atomic() ? " atomic" : " legacy") + ", rotation " +
                     kms::rotation_name(options_.mounting.rotation) + (options_.mounting.mirror ? " mirrored" : "") +
                     ", hotplug from " + io_->hotplug_source();
  return name;
}

}  // namespace

Result<std::unique_ptr<KmsDisplay>> open_kms_display(const KmsDisplayOptions& options) {
  auto display = std::make_unique<KmsDisplayImpl>(options);
  if (Status s = display->open(); !s) return s.error();
  return std::unique_ptr<KmsDisplay>(std::move(display));
}

}  // namespace kiosk::hal
