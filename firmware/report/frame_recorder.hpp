// --frames-out: the sim board's frames as numbered PNGs (frame_00000.png ...), every Nth
// tick, read back from the display after it presented. Runs after the tick's counted part: it
// writes files and allocates (libpng), which a real board never does.
#pragma once

#include <filesystem>
#include <string>

#include "hal/display.hpp"
#include "render/image_io/png_image.hpp"

namespace kiosk::firmware {

class FrameRecorder {
 public:
  FrameRecorder(std::filesystem::path dir, int every, hal::DisplaySize size);
  Status capture(hal::Display& display, std::uint64_t tick);
  int frames_written() const { return written_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int every_;
  int written_ = 0;
  render::Image image_;
};

}  // namespace kiosk::firmware
