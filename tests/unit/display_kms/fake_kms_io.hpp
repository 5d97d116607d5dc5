// A KmsIo with no kernel: a device description the test edits, four GBM-like buffers, flips
// that complete when the test says (or at once), errors on demand, and counts of every call.
// Shared by the unit tests and bench_display_kms. Allocates nothing per frame.
#pragma once

#include <array>
#include <cerrno>

#include "hal/display_kms/kms_io.hpp"

namespace kiosk::hal::kms::testing {

class FakeKmsIo final : public KmsIo {
 public:
  static constexpr int kBuffers = 4;  // Mesa's GBM surfaces have four colour buffers

  Device device;                // what probe() returns
  bool flips_complete = true;   // wait_flip finds the pending flip done
  int next_flip_result = 0;     // request_flip's answer (0 or -errno), kept until changed
  int next_modeset_result = 0;  // modeset's answer
  int set_master_result = 0;
  int pending_hotplug = 0;  // events take_hotplug_events hands out next
  std::int64_t clock_ns = 1'000'000'000;

  int swaps = 0, locks = 0, releases = 0, flips = 0, waits = 0, modesets = 0, probes = 0, master_calls = 0;
  std::uint32_t last_flip_fb = 0, last_modeset_fb = 0;
  OutputChoice last_modeset;
  bool flip_in_flight = false;

  int locked_count() const {
    int n = 0;
    for (bool l : locked_) n += l ? 1 : 0;
    return n;
  }
  int max_locked = 0;

  Status swap_buffers() override {
    ++swaps;
    return {};
  }
  Result<ScanoutBuffer> lock_front_buffer() override {
    for (int i = 0; i < kBuffers; ++i) {
      if (locked_[i]) continue;
      locked_[i] = true;
      ++locks;
      if (locked_count() > max_locked) max_locked = locked_count();
      return ScanoutBuffer{&handles_[i], static_cast<std::uint32_t>(100 + i)};
    }
    return make_error("fake: every buffer is locked (a buffer was leaked)");
  }
  void release_buffer(ScanoutBuffer b) override {
    const auto i = static_cast<int*>(b.handle) - handles_.data();
    if (i >= 0 && i < kBuffers && locked_[i]) {
      locked_[i] = false;
      ++releases;
    }
  }
  int request_flip(std::uint32_t fb_id) override {
    ++flips;
    if (next_flip_result != 0) return next_flip_result;
    if (flip_in_flight) return -EBUSY;  // as the kernel answers a second flip
    flip_in_flight = true;
    last_flip_fb = fb_id;
    return 0;
  }
  int wait_flip(int, std::int64_t* completed_ns) override {
    ++waits;
    if (!flip_in_flight || !flips_complete) return 0;
    flip_in_flight = false;
    *completed_ns = clock_ns;
    return 1;
  }
  int take_hotplug_events() override {
    const int n = pending_hotplug;
    pending_hotplug = 0;
    return n;
  }
  std::int64_t now_ns() override { return clock_ns; }
  Result<Device> probe() override {
    ++probes;
    return device;
  }
  int modeset(const OutputChoice& choice, std::uint32_t fb_id) override {
    ++modesets;
    if (next_modeset_result != 0) return next_modeset_result;
    flip_in_flight = false;
    last_modeset = choice;
    last_modeset_fb = fb_id;
    return 0;
  }
  int set_master() override {
    ++master_calls;
    return set_master_result;
  }

 private:
  std::array<int, kBuffers> handles_{};
  std::array<bool, kBuffers> locked_{};
};

// A bochs-like device: one CRTC, Virtual-1 connected (1280x800@75 preferred, 1920x1080@60,
// 1024x768@60), and a disconnected HDMI-A-1.
inline Device bochs_like_device() {
  Device d;
  d.path = "/dev/dri/card0";
  d.driver = "bochs-drm";
  d.crtc_ids = {35};
  Connector virt{31, "Virtual-1", true, 35, 0x1, {}};
  virt.modes = {{1280, 800, 75, true, 0}, {1920, 1080, 60, false, 1}, {1024, 768, 60, false, 2}};
  Connector hdmi{40, "HDMI-A-1", false, 0, 0x1, {}};
  d.connectors = {virt, hdmi};
  return d;
}

}  // namespace kiosk::hal::kms::testing
