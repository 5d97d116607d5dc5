#include "scanout_reader.hpp"

#include <drm.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstring>

namespace kiosk::vmtest {

ScanoutReader::~ScanoutReader() {
  if (fd_ >= 0) close(fd_);
}

Status ScanoutReader::open(const std::string& card) {
  fd_ = ::open(card.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) return make_error(card + ": " + std::strerror(errno));
  return {};
}

Status ScanoutReader::map_current(const std::uint8_t*& base, std::uint32_t& pitch, std::uint32_t& w, std::uint32_t& h,
                                  std::size_t& size) {
  drmModeRes* res = drmModeGetResources(fd_);
  if (res == nullptr) return make_error("scanout: drmModeGetResources failed");
  std::uint32_t fb_id = 0;
  for (int i = 0; i < res->count_crtcs && fb_id == 0; ++i) {
    drmModeCrtc* crtc = drmModeGetCrtc(fd_, res->crtcs[i]);
    if (crtc != nullptr && crtc->mode_valid && crtc->buffer_id != 0) fb_id = crtc->buffer_id;
    drmModeFreeCrtc(crtc);
  }
  drmModeFreeResources(res);
  if (fb_id == 0) return make_error("scanout: no CRTC scans out a framebuffer");
  drmModeFB* fb = drmModeGetFB(fd_, fb_id);
  if (fb == nullptr) return make_error("scanout: drmModeGetFB failed");
  w = fb->width, h = fb->height, pitch = fb->pitch;
  const std::uint32_t handle = fb->handle;
  drmModeFreeFB(fb);
  if (handle == 0) return make_error("scanout: drmModeGetFB gave no handle (not root?)");
  drm_mode_map_dumb map{};
  map.handle = handle;
  const int r = drmIoctl(fd_, DRM_IOCTL_MODE_MAP_DUMB, &map);
  if (r != 0) {
    drm_gem_close close_req{handle, 0};
    drmIoctl(fd_, DRM_IOCTL_GEM_CLOSE, &close_req);
    return make_error(std::string("scanout: MAP_DUMB failed: ") + std::strerror(errno));
  }
  size = static_cast<std::size_t>(pitch) * h;
  void* p = mmap(nullptr, size, PROT_READ, MAP_SHARED, fd_, static_cast<off_t>(map.offset));
  drm_gem_close close_req{handle, 0};
  drmIoctl(fd_, DRM_IOCTL_GEM_CLOSE, &close_req);
  if (p == MAP_FAILED) return make_error(std::string("scanout: mmap: ") + std::strerror(errno));
  base = static_cast<const std::uint8_t*>(p);
  return {};
}

Status ScanoutReader::read(std::vector<std::uint8_t>& rgba, int& width_px, int& height_px) {
  const std::uint8_t* base = nullptr;
  std::uint32_t pitch = 0, w = 0, h = 0;
  std::size_t size = 0;
  if (Status s = map_current(base, pitch, w, h, size); !s) return s;
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::uint8_t* px = base + static_cast<std::size_t>(y) * pitch + 4 * x;  // B G R X
      std::uint8_t* out = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      out[0] = px[2], out[1] = px[1], out[2] = px[0], out[3] = 255;
    }
  munmap(const_cast<std::uint8_t*>(base), size);
  width_px = static_cast<int>(w), height_px = static_cast<int>(h);
  return {};
}

Status ScanoutReader::read_pixels_at(const int* xs, const int* ys, int count, std::uint8_t* rgb_out) {
  const std::uint8_t* base = nullptr;
  std::uint32_t pitch = 0, w = 0, h = 0;
  std::size_t size = 0;
  if (Status s = map_current(base, pitch, w, h, size); !s) return s;
  for (int i = 0; i < count; ++i) {
    const std::uint8_t* px = base + static_cast<std::size_t>(ys[i]) * pitch + 4 * xs[i];
    rgb_out[3 * i] = px[2], rgb_out[3 * i + 1] = px[1], rgb_out[3 * i + 2] = px[0];
  }
  munmap(const_cast<std::uint8_t*>(base), size);
  return {};
}

}  // namespace kiosk::vmtest
