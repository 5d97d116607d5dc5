// hal::Display: where the renderer's frames go. A backend owns the EGL display, context and
// render target (an FBO for the offscreen backend, a GBM surface + KMS page flips later) and
// makes its GLES 3 context current; runtime/render draws into framebuffer() and never sees EGL.
//
// Frame protocol, on the thread that opened the display:
//   begin_frame()   make the context current, bind framebuffer(), set the viewport to size()
//   ...draw...      (kiosk::render::Renderer)
//   present()       finish the frame: glFinish offscreen, swap + page flip on KMS
//   read_pixels()   optional: the last presented frame as RGBA8, rows top to bottom
// presentation_stats() says what reached the screen: READY=1 waits for the first frame shown
// (on KMS the first completed flip, not merely the first present), and the report counts it.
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

// What presentation has done since open, in terms every backend shares. A backend that shows
// a frame the moment present() returns (offscreen: the FBO is the screen) counts every
// present as shown and never has an outage.
struct DisplayStats {
  std::uint64_t frames_presented = 0;       // present() calls
  std::uint64_t frames_shown = 0;           // frames that reached the screen (KMS: flips completed)
  std::uint64_t flips_missed = 0;           // frames dropped because the previous one was still queued
  std::uint64_t frames_dropped_outage = 0;  // frames rendered while no output was usable
  std::uint64_t outages = 0;                // output lost (unplugged, DRM master lost), each counted once
  std::int64_t outage_ns = 0;               // time without an output, an outage still going on included
  std::int64_t first_shown_ns = -1;         // CLOCK_MONOTONIC when the first frame was on screen; -1: none yet
  bool on_screen = false;                   // a frame of ours is being shown now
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
  // Cheap and allocation-free: the loop may ask every tick.
  virtual DisplayStats presentation_stats() const = 0;
  // "llvmpipe (LLVM 15.0.6, 256 bits) / OpenGL ES 3.2 Mesa 22.3.6 / surfaceless": for logs.
  virtual std::string describe() const = 0;
};

}  // namespace kiosk::hal
