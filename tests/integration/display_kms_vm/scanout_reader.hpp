// Reads what the CRTC scans out, independently of the display backend: its own fd on the
// card, drmModeGetCrtc → the framebuffer on screen → drmModeGetFB → a dumb-buffer map
// (kms_swrast's buffers are dumb buffers). Needs root or master (GetFB hands out handles).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::vmtest {

class ScanoutReader {
 public:
  ~ScanoutReader();
  Status open(const std::string& card);
  int fd() const { return fd_; }
  // The on-screen framebuffer as RGBA8 top-down; width/height of the CRTC's mode.
  Status read(std::vector<std::uint8_t>& rgba, int& width_px, int& height_px);
  // One pixel of the on-screen framebuffer (RGB), cheap enough to call each frame.
  Status read_pixels_at(const int* xs, const int* ys, int count, std::uint8_t* rgb_out);

 private:
  Status map_current(const std::uint8_t*& base, std::uint32_t& pitch, std::uint32_t& w, std::uint32_t& h,
                     std::size_t& size);
  int fd_ = -1;
  std::uint32_t crtc_id_ = 0;
};

}  // namespace kiosk::vmtest
