// The final blit that mounts the image on the projector: the renderer draws the logical image
// into an FBO (RGBA8 texture + depth/stencil), and present() draws it onto the window surface
// with the quad of mounting.hpp (rotation, mirror). Inactive (framebuffer 0, no pass) when
// the mounting is rotation 0 without mirror.
#pragma once

#include <GLES3/gl3.h>

#include "core/result.hpp"
#include "hal/display_kms/kms_display.hpp"

namespace kiosk::hal::kms {

class MountingBlit {
 public:
  Status create(const Mounting& mounting, DisplaySize logical);
  void destroy();
  bool active() const { return fbo_ != 0; }
  GLuint framebuffer() const { return fbo_; }
  // Draws the FBO onto framebuffer 0 of `scanout` size and leaves the FBO bound again.
  void draw(DisplaySize scanout);

 private:
  GLuint fbo_ = 0, texture_ = 0, depth_ = 0, program_ = 0, vbo_ = 0, vao_ = 0;
};

}  // namespace kiosk::hal::kms
