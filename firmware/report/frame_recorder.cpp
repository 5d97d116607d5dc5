#include "firmware/report/frame_recorder.hpp"

#include <cstdio>

namespace kiosk::firmware {

FrameRecorder::FrameRecorder(std::filesystem::path dir, int every, hal::DisplaySize size)
    : dir_(std::move(dir)), every_(every < 1 ? 1 : every) {
  image_.width = size.width_px;
  image_.height = size.height_px;
  image_.rgba.assign(static_cast<std::size_t>(size.width_px) * size.height_px * 4, 0);
}

Status FrameRecorder::capture(hal::Display& display, std::uint64_t tick) {
  if (tick % static_cast<std::uint64_t>(every_) != 0) return {};
  if (Status s = display.read_pixels(image_.rgba); !s) return s;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", written_);
  if (Status s = render::write_png((dir_ / name).string(), image_); !s) return s;
  ++written_;
  return {};
}

}  // namespace kiosk::firmware
