// The seam between the presentation logic (KmsPresenter) and the kernel: every DRM, GBM and
// EGL-swap call the per-frame path makes, plus the rare ones (probe, modeset, master,
// hotplug). DrmKmsIo is the real one (libdrm, libgbm, libudev); tests and the benchmark use a
// fake that records calls and fails on demand. Calls return 0 or -errno where the kernel's
// answer decides what happens next (EBUSY: flip still pending, EACCES: master lost).
#pragma once

#include <cstdint>

#include "core/result.hpp"
#include "hal/display_kms/kms_types.hpp"

namespace kiosk::hal::kms {

// A locked GBM front buffer and the DRM framebuffer made for it (cached per buffer).
struct ScanoutBuffer {
  void* handle = nullptr;  // gbm_bo* in the real io
  std::uint32_t fb_id = 0;
  explicit operator bool() const { return handle != nullptr; }
};

class KmsIo {
 public:
  virtual ~KmsIo() = default;

  // --- per frame ---
  virtual Status swap_buffers() = 0;                      // eglSwapBuffers on the GBM surface
  virtual Result<ScanoutBuffer> lock_front_buffer() = 0;  // + drmModeAddFB2 the first time
  virtual void release_buffer(ScanoutBuffer buffer) = 0;
  // Asks for `fb_id` at the next vblank with a completion event; 0 or -errno.
  virtual int request_flip(std::uint32_t fb_id) = 0;
  // Waits up to timeout_ms for the pending flip's event: 1 (done, *completed_ns = the kernel's
  // CLOCK_MONOTONIC timestamp), 0 (not yet) or -errno.
  virtual int wait_flip(int timeout_ms, std::int64_t* completed_ns) = 0;
  // Drains the DRM uevents that arrived for this card without blocking; how many.
  virtual int take_hotplug_events() = 0;
  virtual std::int64_t now_ns() = 0;  // CLOCK_MONOTONIC

  // --- rare: open, hotplug, master ---
  virtual Result<Device> probe() = 0;
  // Sets `choice` with `fb_id` on screen and returns when it is scanned out; 0 or -errno.
  virtual int modeset(const OutputChoice& choice, std::uint32_t fb_id) = 0;
  virtual int set_master() = 0;  // drmSetMaster: 0 or -errno
};

}  // namespace kiosk::hal::kms
