// DRM + GBM side of the KMS backend (kmscube's drm-common / drm-atomic / drm-legacy pattern).
#include "hal/display_kms/drm_kms_io.hpp"

#include <EGL/egl.h>
#include <fcntl.h>
#include <gbm.h>
#include <poll.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <xf86drm.h>

#include <cerrno>
#include <cstring>

namespace kiosk::hal::kms {
namespace {

std::string errno_text(int error) { return std::strerror(error < 0 ? -error : error); }

std::uint32_t find_property(int fd, std::uint32_t object, std::uint32_t type, const char* name) {
  drmModeObjectProperties* props = drmModeObjectGetProperties(fd, object, type);
  if (props == nullptr) return 0;
  std::uint32_t id = 0;
  for (std::uint32_t i = 0; i < props->count_props && id == 0; ++i) {
    drmModePropertyRes* p = drmModeGetProperty(fd, props->props[i]);
    if (p != nullptr && std::strcmp(p->name, name) == 0) id = p->prop_id;
    drmModeFreeProperty(p);
  }
  drmModeFreeObjectProperties(props);
  return id;
}

std::uint64_t property_value(int fd, std::uint32_t object, std::uint32_t type, const char* name) {
  drmModeObjectProperties* props = drmModeObjectGetProperties(fd, object, type);
  if (props == nullptr) return ~0ull;
  std::uint64_t value = ~0ull;
  for (std::uint32_t i = 0; i < props->count_props; ++i) {
    drmModePropertyRes* p = drmModeGetProperty(fd, props->props[i]);
    if (p != nullptr && std::strcmp(p->name, name) == 0) value = props->prop_values[i];
    drmModeFreeProperty(p);
  }
  drmModeFreeObjectProperties(props);
  return value;
}

bool has_connected_connector(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  auto device = probe_card(fd, path, nullptr);
  ::close(fd);
  if (!device) return false;
  for (const Connector& c : device->connectors)
    if (c.connected && !c.modes.empty()) return true;
  return false;
}

}  // namespace

Result<std::unique_ptr<DrmKmsIo>> DrmKmsIo::open(const KmsDisplayOptions& options) {
  std::unique_ptr<DrmKmsIo> io(new DrmKmsIo());
  if (Status s = io->open_card(options); !s) return s.error();
  if (Status s = io->setup_atomic(options.api); !s) return s.error();
  if (Status s = io->create_surface(); !s) return s.error();
  struct stat st {};
  if (fstat(io->fd_, &st) == 0) {
    if (Status s = io->hotplug_.open(st.st_rdev); !s) return s.error();
  }
  return io;
}

Status DrmKmsIo::open_card(const KmsDisplayOptions& options) {
  path_ = options.device;
  if (path_.empty()) {
    const std::vector<std::string> cards = list_card_paths();
    for (const std::string& card : cards)
      if (has_connected_connector(card)) {
        path_ = card;
        break;
      }
    if (path_.empty())
      return make_error(cards.empty() ? "display kms: no DRM card (no /dev/dri/card*)"
                                      : "display kms: no DRM card has a connected connector (" +
                                            std::to_string(cards.size()) + " card(s) looked at)");
  }
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) return make_error(path_ + ": cannot open (" + errno_text(errno) + ")");
  // Opening a card with no master makes us master; set it explicitly to say why it fails.
  if (drmSetMaster(fd_) != 0)
    return make_error(path_ + ": cannot become DRM master (" + errno_text(errno) +
                      "; is another compositor or kmscube running on it?)");
  auto device = probe_card(fd_, path_, &mode_infos_);
  if (!device) return device.error();
  device_ = std::move(*device);
  auto choice = pick_output(device_, options.connector, {options.width_px, options.height_px, options.refresh_hz});
  if (!choice) return choice.error();
  output_ = *choice;
  return {};
}

Status DrmKmsIo::setup_atomic(KmsApi api) {
  if (api != KmsApi::kLegacy) atomic_ = drmSetClientCap(fd_, DRM_CLIENT_CAP_ATOMIC, 1) == 0;
  if (api == KmsApi::kAtomic && !atomic_)
    return make_error(path_ + ": driver " + device_.driver + " has no atomic modesetting");
  if (!atomic_) return {};
  drmModePlaneRes* planes = drmModeGetPlaneResources(fd_);
  if (planes == nullptr) return make_error(path_ + ": drmModeGetPlaneResources failed");
  for (std::uint32_t i = 0; i < planes->count_planes && ids_.plane_id == 0; ++i) {
    drmModePlane* plane = drmModeGetPlane(fd_, planes->planes[i]);
    if (plane == nullptr) continue;
    const bool fits = (plane->possible_crtcs & (1u << output_.crtc_index)) != 0;
    if (fits && property_value(fd_, plane->plane_id, DRM_MODE_OBJECT_PLANE, "type") == DRM_PLANE_TYPE_PRIMARY)
      ids_.plane_id = plane->plane_id;
    drmModeFreePlane(plane);
  }
  drmModeFreePlaneResources(planes);
  if (ids_.plane_id == 0) return make_error(path_ + ": no primary plane for the CRTC");
  const auto plane = [&](const char* n) { return find_property(fd_, ids_.plane_id, DRM_MODE_OBJECT_PLANE, n); };
  ids_.conn_crtc_id = find_property(fd_, output_.connector_id, DRM_MODE_OBJECT_CONNECTOR, "CRTC_ID");
  ids_.crtc_mode_id = find_property(fd_, output_.crtc_id, DRM_MODE_OBJECT_CRTC, "MODE_ID");
  ids_.crtc_active = find_property(fd_, output_.crtc_id, DRM_MODE_OBJECT_CRTC, "ACTIVE");
  ids_.plane_fb_id = plane("FB_ID");
  ids_.plane_crtc_id = plane("CRTC_ID");
  ids_.src_x = plane("SRC_X"), ids_.src_y = plane("SRC_Y");
  ids_.src_w = plane("SRC_W"), ids_.src_h = plane("SRC_H");
  ids_.crtc_x = plane("CRTC_X"), ids_.crtc_y = plane("CRTC_Y");
  ids_.crtc_w = plane("CRTC_W"), ids_.crtc_h = plane("CRTC_H");
  if (ids_.conn_crtc_id == 0 || ids_.crtc_mode_id == 0 || ids_.plane_fb_id == 0)
    return make_error(path_ + ": atomic properties missing (CRTC_ID / MODE_ID / FB_ID)");
  return {};
}

Status DrmKmsIo::create_surface() {
  gbm_ = gbm_create_device(fd_);
  if (gbm_ == nullptr) return make_error(path_ + ": gbm_create_device failed");
  surface_ = gbm_surface_create(gbm_, static_cast<std::uint32_t>(output_.mode.width_px),
                                static_cast<std::uint32_t>(output_.mode.height_px), GBM_FORMAT_XRGB8888,
                                GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
  if (surface_ == nullptr)
    return make_error(path_ + ": gbm_surface_create(" + std::to_string(output_.mode.width_px) + "x" +
                      std::to_string(output_.mode.height_px) + ", XRGB8888) failed");
  return {};
}

DrmKmsIo::~DrmKmsIo() {
  // The EGL surface on the GBM surface is destroyed by the display before this runs.
  for (FbSlot& slot : slots_)
    if (slot.fb_id != 0) drmModeRmFB(fd_, slot.fb_id);
  if (surface_ != nullptr) gbm_surface_destroy(surface_);
  if (gbm_ != nullptr) gbm_device_destroy(gbm_);
  if (mode_blob_ != 0) drmModeDestroyPropertyBlob(fd_, mode_blob_);
  if (fd_ >= 0) ::close(fd_);
}

void DrmKmsIo::attach_egl(void* egl_display, void* egl_surface) {
  egl_display_ = egl_display;
  egl_surface_ = egl_surface;
}

Status DrmKmsIo::swap_buffers() {
  if (eglSwapBuffers(static_cast<EGLDisplay>(egl_display_), static_cast<EGLSurface>(egl_surface_))) return {};
  return make_error("display kms: eglSwapBuffers failed (EGL error " + std::to_string(eglGetError()) + ")");
}

void DrmKmsIo::destroy_fb_slot(gbm_bo*, void* data) {
  auto* slot = static_cast<FbSlot*>(data);
  if (slot->fb_id != 0) drmModeRmFB(slot->owner->fd_, slot->fb_id);
  *slot = {};
}

Result<std::uint32_t> DrmKmsIo::add_framebuffer(gbm_bo* bo) {
  FbSlot* free_slot = nullptr;
  for (FbSlot& slot : slots_)
    if (slot.bo == nullptr) {
      free_slot = &slot;
      break;
    }
  if (free_slot == nullptr) return make_error(path_ + ": more than 8 GBM buffers in the surface");
  std::uint32_t handles[4] = {}, pitches[4] = {}, offsets[4] = {};
  const int planes = gbm_bo_get_plane_count(bo);
  for (int p = 0; p < planes && p < 4; ++p) {
    handles[p] = gbm_bo_get_handle_for_plane(bo, p).u32;
    pitches[p] = gbm_bo_get_stride_for_plane(bo, p);
    offsets[p] = gbm_bo_get_offset(bo, p);
  }
  std::uint32_t fb_id = 0;
  if (drmModeAddFB2(fd_, gbm_bo_get_width(bo), gbm_bo_get_height(bo), gbm_bo_get_format(bo), handles, pitches, offsets,
                    &fb_id, 0) != 0)
    return make_error(path_ + ": drmModeAddFB2 failed (" + errno_text(errno) + ")");
  *free_slot = {bo, fb_id, this};
  gbm_bo_set_user_data(bo, free_slot, &DrmKmsIo::destroy_fb_slot);
  return fb_id;
}

Result<ScanoutBuffer> DrmKmsIo::lock_front_buffer() {
  gbm_bo* bo = gbm_surface_lock_front_buffer(surface_);
  if (bo == nullptr) return make_error(path_ + ": gbm_surface_lock_front_buffer failed");
  if (auto* slot = static_cast<FbSlot*>(gbm_bo_get_user_data(bo)); slot != nullptr)
    return ScanoutBuffer{bo, slot->fb_id};
  auto fb = add_framebuffer(bo);
  if (!fb) {
    gbm_surface_release_buffer(surface_, bo);
    return fb.error();
  }
  return ScanoutBuffer{bo, *fb};
}

void DrmKmsIo::release_buffer(ScanoutBuffer buffer) {
  if (buffer.handle != nullptr) gbm_surface_release_buffer(surface_, static_cast<gbm_bo*>(buffer.handle));
}

int DrmKmsIo::request_flip(std::uint32_t fb_id) {
  flip_done_ = false;
  if (!atomic_) {
    const int r = drmModePageFlip(fd_, output_.crtc_id, fb_id, DRM_MODE_PAGE_FLIP_EVENT, this);
    return r == 0 ? 0 : (r < 0 ? r : -errno);
  }
  // One object, one property: built on the stack, because drmModeAtomicCommit allocates.
  std::uint32_t objects[1] = {ids_.plane_id};
  std::uint32_t prop_counts[1] = {1};
  std::uint32_t props[1] = {ids_.plane_fb_id};
  std::uint64_t values[1] = {fb_id};
  drm_mode_atomic request{};
  request.flags = DRM_MODE_ATOMIC_NONBLOCK | DRM_MODE_PAGE_FLIP_EVENT;
  request.count_objs = 1;
  request.objs_ptr = reinterpret_cast<std::uintptr_t>(objects);
  request.count_props_ptr = reinterpret_cast<std::uintptr_t>(prop_counts);
  request.props_ptr = reinterpret_cast<std::uintptr_t>(props);
  request.prop_values_ptr = reinterpret_cast<std::uintptr_t>(values);
  request.user_data = reinterpret_cast<std::uintptr_t>(this);
  return drmIoctl(fd_, DRM_IOCTL_MODE_ATOMIC, &request) == 0 ? 0 : -errno;
}

void DrmKmsIo::on_flip(int, unsigned, unsigned sec, unsigned usec, void* data) {
  auto* io = static_cast<DrmKmsIo*>(data);
  io->flip_done_ = true;
  io->flip_ns_ = static_cast<std::int64_t>(sec) * 1000000000 + static_cast<std::int64_t>(usec) * 1000;
}

int DrmKmsIo::wait_flip(int timeout_ms, std::int64_t* completed_ns) {
  drmEventContext context{};
  context.version = 2;
  context.page_flip_handler = &DrmKmsIo::on_flip;
  const std::int64_t deadline = now_ns() + static_cast<std::int64_t>(timeout_ms) * 1000000;
  while (!flip_done_) {
    const std::int64_t left_ms = (deadline - now_ns() + 999999) / 1000000;
    pollfd p{fd_, POLLIN, 0};
    const int r = poll(&p, 1, left_ms > 0 ? static_cast<int>(left_ms) : 0);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return -errno;
    if (r == 0) return 0;
    if (drmHandleEvent(fd_, &context) != 0) return -EIO;
  }
  flip_done_ = false;
  *completed_ns = flip_ns_;
  return 1;
}

std::int64_t DrmKmsIo::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

Result<Device> DrmKmsIo::probe() { return probe_card(fd_, path_, &mode_infos_); }

const drmModeModeInfo* DrmKmsIo::mode_info(const OutputChoice& choice) const {
  for (const auto& [connector, modes] : mode_infos_)
    if (connector == choice.connector_id && choice.mode.index < static_cast<int>(modes.size()))
      return &modes[static_cast<std::size_t>(choice.mode.index)];
  return nullptr;
}

int DrmKmsIo::modeset(const OutputChoice& choice, std::uint32_t fb_id) {
  const drmModeModeInfo* mode = mode_info(choice);
  if (mode == nullptr) return -EINVAL;
  output_ = choice;
  return atomic_ ? modeset_atomic(choice, *mode, fb_id) : modeset_legacy(choice, *mode, fb_id);
}

int DrmKmsIo::modeset_legacy(const OutputChoice& choice, const drmModeModeInfo& mode, std::uint32_t fb_id) {
  std::uint32_t connector = choice.connector_id;
  drmModeModeInfo m = mode;
  return drmModeSetCrtc(fd_, choice.crtc_id, fb_id, 0, 0, &connector, 1, &m) == 0 ? 0 : -errno;
}

int DrmKmsIo::modeset_atomic(const OutputChoice& choice, const drmModeModeInfo& mode, std::uint32_t fb_id) {
  if (mode_blob_ != 0) drmModeDestroyPropertyBlob(fd_, mode_blob_);
  mode_blob_ = 0;
  if (drmModeCreatePropertyBlob(fd_, &mode, sizeof mode, &mode_blob_) != 0) return -errno;
  drmModeAtomicReq* req = drmModeAtomicAlloc();
  if (req == nullptr) return -ENOMEM;
  const std::uint64_t w = mode.hdisplay, h = mode.vdisplay;
  const std::uint32_t plane = ids_.plane_id, crtc = choice.crtc_id;
  drmModeAtomicAddProperty(req, choice.connector_id, ids_.conn_crtc_id, crtc);
  drmModeAtomicAddProperty(req, crtc, ids_.crtc_mode_id, mode_blob_);
  drmModeAtomicAddProperty(req, crtc, ids_.crtc_active, 1);
  drmModeAtomicAddProperty(req, plane, ids_.plane_fb_id, fb_id);
  drmModeAtomicAddProperty(req, plane, ids_.plane_crtc_id, crtc);
  drmModeAtomicAddProperty(req, plane, ids_.src_x, 0);
  drmModeAtomicAddProperty(req, plane, ids_.src_y, 0);
  drmModeAtomicAddProperty(req, plane, ids_.src_w, w << 16);  // 16.16 fixed point
  drmModeAtomicAddProperty(req, plane, ids_.src_h, h << 16);
  drmModeAtomicAddProperty(req, plane, ids_.crtc_x, 0);
  drmModeAtomicAddProperty(req, plane, ids_.crtc_y, 0);
  drmModeAtomicAddProperty(req, plane, ids_.crtc_w, w);
  drmModeAtomicAddProperty(req, plane, ids_.crtc_h, h);
  int r = drmModeAtomicCommit(fd_, req, DRM_MODE_ATOMIC_TEST_ONLY | DRM_MODE_ATOMIC_ALLOW_MODESET, nullptr);
  if (r == 0) r = drmModeAtomicCommit(fd_, req, DRM_MODE_ATOMIC_ALLOW_MODESET, nullptr);
  if (r > 0) r = -r;  // libdrm returns -errno; be safe with drivers that return errno
  drmModeAtomicFree(req);
  return r;
}

int DrmKmsIo::set_master() { return drmSetMaster(fd_) == 0 ? 0 : -errno; }

Status DrmKmsIo::read_buffer(ScanoutBuffer buffer, std::span<std::uint8_t> out) const {
  auto* bo = static_cast<gbm_bo*>(buffer.handle);
  if (bo == nullptr) return make_error("display kms: read_pixels: nothing on screen yet");
  const std::uint32_t w = gbm_bo_get_width(bo), h = gbm_bo_get_height(bo);
  if (out.size() != static_cast<std::size_t>(w) * h * 4)
    return make_error("display kms: read_pixels: buffer has " + std::to_string(out.size()) +
                      " bytes, the scanout needs " + std::to_string(std::size_t{w} * h * 4));
  std::uint32_t stride = 0;
  void* map_data = nullptr;
  auto* base = static_cast<const std::uint8_t*>(gbm_bo_map(bo, 0, 0, w, h, GBM_BO_TRANSFER_READ, &stride, &map_data));
  if (base == nullptr) return make_error(path_ + ": gbm_bo_map of the front buffer failed");
  for (std::uint32_t y = 0; y < h; ++y) {
    const std::uint8_t* row = base + static_cast<std::size_t>(y) * stride;
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(y) * w * 4;
    for (std::uint32_t x = 0; x < w; ++x) {  // XRGB8888 little endian: B, G, R, X
      dst[4 * x + 0] = row[4 * x + 2];
      dst[4 * x + 1] = row[4 * x + 1];
      dst[4 * x + 2] = row[4 * x + 0];
      dst[4 * x + 3] = 255;
    }
  }
  gbm_bo_unmap(bo, map_data);
  return {};
}

}  // namespace kiosk::hal::kms
