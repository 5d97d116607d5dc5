// The real KmsIo: a DRM card (libdrm), a GBM device and scanout surface on it (libgbm), the
// EGL surface's swap, DRM page flips (atomic or legacy) and hotplug uevents (UdevHotplug).
// Open order follows kmscube's drm-common / drm-atomic / drm-legacy; every call is checked and
// an error names the device and the call.
#pragma once

#include <xf86drmMode.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/display_kms/kms_display.hpp"
#include "hal/display_kms/kms_io.hpp"
#include "hal/display_kms/output_pick.hpp"
#include "hal/display_kms/udev_hotplug.hpp"

struct gbm_device;
struct gbm_surface;
struct gbm_bo;

namespace kiosk::hal::kms {

class DrmKmsIo final : public KmsIo {
 public:
  // Opens the card (options.device or the first with a connected connector), becomes master,
  // picks the output and creates the GBM surface of the mode's size.
  static Result<std::unique_ptr<DrmKmsIo>> open(const KmsDisplayOptions& options);
  ~DrmKmsIo() override;

  const OutputChoice& initial_output() const { return output_; }
  const Device& device() const { return device_; }
  bool atomic() const { return atomic_; }
  gbm_device* gbm() const { return gbm_; }
  gbm_surface* surface() const { return surface_; }
  int fd() const { return fd_; }
  const char* hotplug_source() const { return hotplug_.source(); }
  void attach_egl(void* egl_display, void* egl_surface);
  // Copies a locked buffer (XRGB8888) into `out` as RGBA8, row 0 = top of the scanout.
  Status read_buffer(ScanoutBuffer buffer, std::span<std::uint8_t> out) const;

  Status swap_buffers() override;
  Result<ScanoutBuffer> lock_front_buffer() override;
  void release_buffer(ScanoutBuffer buffer) override;
  int request_flip(std::uint32_t fb_id) override;
  int wait_flip(int timeout_ms, std::int64_t* completed_ns) override;
  int take_hotplug_events() override { return hotplug_.take_events(); }
  std::int64_t now_ns() override;
  Result<Device> probe() override;
  int modeset(const OutputChoice& choice, std::uint32_t fb_id) override;
  int set_master() override;

 private:
  struct FbSlot {
    gbm_bo* bo = nullptr;
    std::uint32_t fb_id = 0;
    DrmKmsIo* owner = nullptr;
  };
  struct AtomicIds {
    std::uint32_t plane_id = 0;
    std::uint32_t conn_crtc_id = 0, crtc_mode_id = 0, crtc_active = 0;
    std::uint32_t plane_fb_id = 0, plane_crtc_id = 0;
    std::uint32_t src_x = 0, src_y = 0, src_w = 0, src_h = 0;
    std::uint32_t crtc_x = 0, crtc_y = 0, crtc_w = 0, crtc_h = 0;
  };

  DrmKmsIo() = default;
  Status open_card(const KmsDisplayOptions& options);
  Status setup_atomic(KmsApi api);
  Status create_surface();
  const drmModeModeInfo* mode_info(const OutputChoice& choice) const;
  int modeset_atomic(const OutputChoice& choice, const drmModeModeInfo& mode, std::uint32_t fb);
  int modeset_legacy(const OutputChoice& choice, const drmModeModeInfo& mode, std::uint32_t fb);
  Result<std::uint32_t> add_framebuffer(gbm_bo* bo);
  static void destroy_fb_slot(gbm_bo* bo, void* data);
  static void on_flip(int fd, unsigned frame, unsigned sec, unsigned usec, void* data);

  std::string path_;
  int fd_ = -1;
  bool atomic_ = false;
  Device device_;
  std::vector<std::pair<std::uint32_t, std::vector<drmModeModeInfo>>> mode_infos_;
  OutputChoice output_;
  AtomicIds ids_;
  std::uint32_t mode_blob_ = 0;
  gbm_device* gbm_ = nullptr;
  gbm_surface* surface_ = nullptr;
  std::array<FbSlot, 8> slots_{};
  void* egl_display_ = nullptr;
  void* egl_surface_ = nullptr;
  bool flip_done_ = false;
  std::int64_t flip_ns_ = 0;
  UdevHotplug hotplug_;
};

// Probes one card into a kms::Device (and the kernel's mode structs per connector).
Result<Device> probe_card(int fd, const std::string& path,
                          std::vector<std::pair<std::uint32_t, std::vector<drmModeModeInfo>>>* mode_infos);

// /dev/dri/card* primary nodes in order.
std::vector<std::string> list_card_paths();

}  // namespace kiosk::hal::kms
