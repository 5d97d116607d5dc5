// hal::Display: where the renderer's frames go. A backend owns the EGL display, context and
// render target (an FBO for the offscreen backend, a GBM surface + KMS page flips later) and
// makes its GLES 3 context current; runtime/render draws into framebuffer() and never sees EGL.
//
// Frame protocol, on the thread that opened the display:
//   begin_frame()   make the context current, bind framebuffer(), set the viewport to size()
//   ...draw...      (kiosk::render::Renderer)
//   present()       finish the frame: glFinish offscreen, swap + page flip on KMS
//   read_pixels()   optional: the last presented frame as RGBA8, rows top to bottom
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/result.hpp"

namespace kiosk::hal {

struct DisplaySize {
  int width_px = 0;
  int height_px = 0;
};

class Display {
 public:
  virtual ~Display() = default;

  virtual DisplaySize size() const = 0;
  // The GL framebuffer object name the renderer draws into (0 = the window-system surface).
  virtual std::uint32_t framebuffer() const = 0;
  virtual Status begin_frame() = 0;
  virtual Status present() = 0;
  // Copies the last presented frame into out_rgba (width * height * 4 bytes, row 0 = top).
  virtual Status read_pixels(std::span<std::uint8_t> out_rgba) = 0;
  // "llvmpipe (LLVM 15.0.6, 256 bits) / OpenGL ES 3.2 Mesa 22.3.6 / surfaceless": for logs.
  virtual std::string describe() const = 0;
};

}  // namespace kiosk::hal
