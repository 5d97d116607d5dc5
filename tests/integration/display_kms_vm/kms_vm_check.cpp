// kms_vm_check: the KMS display backend on a real kernel DRM driver (bochs under qemu, run by
// board/vm/vm-test.sh). Renders the renderer's demo scene (runtime/render) with a frame
// number stamped into the top-left corner, presents every frame by page flip, and checks:
//   - frames reach the screen in order: after each present the CRTC's framebuffer (read
//     through its own fd: GetCrtc → GetFB → dumb map) carries a frame number that never goes
//     back (rotation 0 runs)
//   - the scanout of a chosen frame equals the offscreen backend's frame of the same content
//     within a per-pixel tolerance (read both through the backend and through the dumb map)
//   - flips presented / missed, the first flip's time (CLOCK_MONOTONIC ≈ since kernel boot)
//   - optional: a hotplug (the connector forced off and back through sysfs) and a lost DRM
//     master (the master taken by another fd and given back) are survived without restart
// Prints "VMTEST <name> PASS|FAIL key=value..." for the host to collect from the console.
#include <dirent.h>
#include <fcntl.h>
#include <time.h>
#include <unistd.h>
#include <xf86drm.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "demo_scene.hpp"
#include "hal/display_kms/kms_display.hpp"
#include "hal/display_kms/mounting.hpp"
#include "hal/display_offscreen/offscreen_display.hpp"
#include "human_figure.hpp"
#include "malloc_counter.hpp"
#include "render/renderer.hpp"
#include "scanout_reader.hpp"

namespace kiosk::vmtest {
namespace {

constexpr int kMarkerBits = 16;
constexpr int kMarkerBlockPx = 12;

struct Args {
  std::string name = "kms";
  hal::KmsDisplayOptions display;
  int frames = 40;
  int capture_frame = 12;
  int unplug_at = -1;        // frame at which the connector is forced off (-1: no hotplug)
  int unplug_frames = 8;     // frames it stays off
  int steal_master_at = -1;  // frame at which another fd takes the DRM master
  int steal_frames = 20;
  int tolerance = 2;     // per channel
  bool verbose = false;  // a line per frame with its time
};

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto next_int = [&](int& out) { return v && (out = std::atoi(v), ++i, true); };
    if (k == "--name" && v) a.name = v, ++i;
    else if (k == "--api" && v) {
      const std::string api = v;
      ++i;
      a.display.api = api == "legacy"   ? hal::KmsApi::kLegacy
                      : api == "atomic" ? hal::KmsApi::kAtomic
                                        : hal::KmsApi::kAuto;
    } else if (k == "--connector" && v) a.display.connector = v, ++i;
    else if (k == "--device" && v) a.display.device = v, ++i;
    else if (k == "--mode" && v) {
      std::sscanf(v, "%dx%d@%d", &a.display.width_px, &a.display.height_px, &a.display.refresh_hz);
      ++i;
    } else if (k == "--rotation" && v) {
      a.display.mounting.rotation = static_cast<hal::Rotation>(std::atoi(v));
      ++i;
    } else if (k == "--mirror") a.display.mounting.mirror = true;
    else if (k == "--verbose") a.verbose = true;
    else if (k == "--frames") {
      if (!next_int(a.frames)) return false;
    } else if (k == "--capture") {
      if (!next_int(a.capture_frame)) return false;
    } else if (k == "--unplug-at") {
      if (!next_int(a.unplug_at)) return false;
    } else if (k == "--steal-master-at") {
      if (!next_int(a.steal_master_at)) return false;
    } else if (k == "--unplug-frames") {
      if (!next_int(a.unplug_frames)) return false;
    } else if (k == "--steal-frames") {
      if (!next_int(a.steal_frames)) return false;
    } else if (k == "--list-outputs") {
      auto text = hal::list_kms_outputs();
      std::printf("%s", text ? text->c_str() : (text.error().message + "\n").c_str());
      std::exit(text ? 0 : 1);
    } else return false;
  }
  return true;
}

// The frame number in binary, 16 white/black blocks along the logical image's top edge.
void stamp_frame_number(int frame, hal::DisplaySize size, std::uint32_t framebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glEnable(GL_SCISSOR_TEST);
  for (int b = 0; b < kMarkerBits; ++b) {
    const float on = ((frame >> b) & 1) ? 1.0f : 0.0f;
    glScissor(b * kMarkerBlockPx, size.height_px - kMarkerBlockPx, kMarkerBlockPx, kMarkerBlockPx);
    glClearColor(on, on, on, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

struct Scene {
  Skeleton skeleton = render::testing::make_test_human();
  render::testing::DemoScene demo;
  std::unique_ptr<render::Renderer> renderer;

  Status open() {
    auto r = render::Renderer::create(skeleton, render::RendererConfig{});
    if (!r) return r.error();
    renderer = std::move(*r);
    render::testing::make_demo_scene(skeleton, 0.0f, demo);
    return {};
  }
  Status draw(int frame, hal::Display& display) {
    if (Status s = display.begin_frame(); !s) return s;
    demo.frame.overlays.current_leg.reveal_fraction = static_cast<float>(frame % 50) / 50.0f;
    const hal::DisplaySize size = display.size();
    if (Status s = renderer->render(demo.frame, {display.framebuffer(), size.width_px, size.height_px}); !s) return s;
    stamp_frame_number(frame, size, display.framebuffer());
    return {};
  }
};

// Decodes the frame number at the scanout's top-left (rotation 0); -1 if a block is neither
// black nor white (a torn or foreign image).
int read_frame_number(ScanoutReader& reader) {
  int xs[kMarkerBits], ys[kMarkerBits];
  std::uint8_t rgb[3 * kMarkerBits];
  for (int b = 0; b < kMarkerBits; ++b) xs[b] = b * kMarkerBlockPx + kMarkerBlockPx / 2, ys[b] = 6;
  if (!reader.read_pixels_at(xs, ys, kMarkerBits, rgb)) return -2;
  int value = 0;
  for (int b = 0; b < kMarkerBits; ++b) {
    const int g = rgb[3 * b + 1];
    if (g > 40 && g < 215) return -1;
    if (g >= 215) value |= 1 << b;
  }
  return value;
}

struct Comparison {
  int max_diff = 0;
  long over_tolerance = 0;
  long pixels = 0;
};

Comparison compare_rgb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int tolerance) {
  Comparison c;
  c.pixels = static_cast<long>(a.size() / 4);
  if (a.size() != b.size()) return {255, c.pixels, c.pixels};
  for (std::size_t p = 0; p < a.size(); p += 4) {
    int worst = 0;
    for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(int(a[p + ch]) - int(b[p + ch])));
    c.max_diff = std::max(c.max_diff, worst);
    if (worst > tolerance) ++c.over_tolerance;
  }
  return c;
}

// The scanout (mounted) image turned back into the logical image.
std::vector<std::uint8_t> unmount(const std::vector<std::uint8_t>& scanout, hal::DisplaySize s,
                                  const hal::Mounting& m) {
  const hal::DisplaySize l = hal::kms::logical_size(m, s);
  std::vector<std::uint8_t> out(scanout.size());
  for (int y = 0; y < s.height_px; ++y)
    for (int x = 0; x < s.width_px; ++x) {
      const auto p = hal::kms::logical_pixel_from_scanout(m, s, {x, y});
      std::memcpy(&out[(static_cast<std::size_t>(p.y_px) * l.width_px + p.x_px) * 4],
                  &scanout[(static_cast<std::size_t>(y) * s.width_px + x) * 4], 4);
    }
  return out;
}

// The display's own fd on the card: the one in /proc/self/fd that is not the reader's.
int find_display_fd(int reader_fd) {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return -1;
  int found = -1;
  while (dirent* e = readdir(dir)) {
    const int fd = std::atoi(e->d_name);
    if (fd <= 2 || fd == reader_fd) continue;
    char target[256] = {};
    const std::string link = std::string("/proc/self/fd/") + e->d_name;
    if (readlink(link.c_str(), target, sizeof target - 1) > 0 && std::strncmp(target, "/dev/dri/card", 13) == 0)
      found = fd;
  }
  closedir(dir);
  return found;
}

bool write_sysfs(const std::string& path, const char* value) {
  const int fd = open(path.c_str(), O_WRONLY);
  if (fd < 0) return false;
  const bool ok = write(fd, value, std::strlen(value)) == static_cast<ssize_t>(std::strlen(value));
  close(fd);
  return ok;
}

// Forces the connector's status and sends the card's change uevent, as a real plug does.
bool force_connector(const std::string& card, const std::string& connector, const char* status) {
  const std::string base = "/sys/class/drm/" + card;
  return write_sysfs(base + "-" + connector + "/status", status) && write_sysfs(base + "/uevent", "change");
}

struct RunResult {
  bool ok = true;
  std::string failures;
  void fail(const std::string& why) {
    ok = false;
    failures += (failures.empty() ? "" : "; ") + why;
  }
};

int run(const Args& args) {
  const std::int64_t start_ns = now_ns();
  RunResult result;
  auto opened = hal::open_kms_display(args.display);
  if (!opened) {
    std::printf("VMTEST %s FAIL open: %s\n", args.name.c_str(), opened.error().message.c_str());
    return 1;
  }
  std::unique_ptr<hal::KmsDisplay> display = std::move(*opened);
  const std::int64_t opened_ns = now_ns();
  std::printf("vm-check %s: %s\n", args.name.c_str(), display->describe().c_str());
  Scene scene;
  if (Status s = scene.open(); !s) {
    std::printf("VMTEST %s FAIL renderer: %s\n", args.name.c_str(), s.error().message.c_str());
    return 1;
  }
  const std::int64_t renderer_ns = now_ns();
  const hal::DisplaySize logical = display->size();
  const hal::Mounting mounting = args.display.mounting;
  const bool check_order = mounting.rotation == hal::Rotation::k0 && !mounting.mirror;
  ScanoutReader reader;
  if (Status s = reader.open(args.display.device.empty() ? "/dev/dri/card0" : args.display.device); !s)
    result.fail(s.error().message);
  const std::string connector = args.display.connector.empty() ? "Virtual-1" : args.display.connector;
  std::vector<std::uint8_t> via_backend(static_cast<std::size_t>(logical.width_px) * logical.height_px * 4);
  std::vector<std::uint8_t> via_dumb;
  int last_seen = -1, distinct_seen = 0, lagging = 0;
  std::int64_t frame_ns_sum = 0, present_ns_sum = 0;
  long present_frames = 0, present_mallocs = 0, draw_frames = 0, draw_mallocs = 0;
  for (int i = 0; i < args.frames; ++i) {
    if (i == args.unplug_at && !force_connector("card0", connector, "off"))
      result.fail("cannot force the connector off");
    if (i == args.unplug_at + args.unplug_frames && args.unplug_at >= 0 &&
        !force_connector("card0", connector, "detect"))
      result.fail("cannot give the connector back");
    if (i == args.steal_master_at) {
      const int fd = find_display_fd(reader.fd());
      if (fd < 0 || drmDropMaster(fd) != 0 || drmSetMaster(reader.fd()) != 0) result.fail("cannot take the master");
    }
    if (i == args.steal_master_at + args.steal_frames && args.steal_master_at >= 0) drmDropMaster(reader.fd());
    const std::int64_t t0 = now_ns();
    const long draw_mallocs_before = malloc_count();
    count_mallocs(true);
    const Status drawn = scene.draw(i, *display);
    glFinish();  // the rasterising done, so present() below is the KMS path alone
    count_mallocs(false);
    if (i >= 2) draw_mallocs += malloc_count() - draw_mallocs_before, ++draw_frames;
    if (!drawn) {
      result.fail("draw: " + drawn.error().message);
      break;
    }
    const std::int64_t t1 = now_ns();
    // Steady frames only: a hotplug's probe or a modeset may allocate (rare, not per frame).
    const hal::KmsStats before = display->stats();
    const long mallocs_before = malloc_count();
    count_mallocs(true);
    const Status presented = display->present();
    count_mallocs(false);
    const hal::KmsStats after = display->stats();
    const bool steady =
        i >= 2 && after.modesets == before.modesets && after.hotplug_events == before.hotplug_events && after.on_screen;
    if (steady) present_ns_sum += now_ns() - t1, ++present_frames, present_mallocs += malloc_count() - mallocs_before;
    if (!presented) {
      result.fail("present: " + presented.error().message);
      break;
    }
    frame_ns_sum += now_ns() - t0;
    if (args.verbose) std::printf("vm-check %s: frame %d %.1f ms\n", args.name.c_str(), i, (now_ns() - t0) / 1e6);
    if (i == 0)
      std::printf("vm-check %s: first frame on screen %.1f ms after start\n", args.name.c_str(),
                  (now_ns() - start_ns) / 1e6);
    if (check_order) {
      const int seen = read_frame_number(reader);
      if (seen < 0 && display->stats().on_screen)
        result.fail("frame " + std::to_string(i) + ": scanout marker unreadable");
      if (seen >= 0 && seen < last_seen)
        result.fail("frame " + std::to_string(i) + ": screen went back to " + std::to_string(seen));
      if (seen > last_seen) ++distinct_seen, last_seen = seen;
      if (display->stats().on_screen && seen >= 0 && seen < i - 1) ++lagging;
    }
    if (i == args.capture_frame) {
      if (Status s = display->read_pixels(via_backend); !s) result.fail("read_pixels: " + s.error().message);
      int w = 0, h = 0;
      if (Status s = reader.read(via_dumb, w, h); !s) result.fail(s.error().message);
      else via_dumb = unmount(via_dumb, {w, h}, mounting);
    }
  }
  const hal::KmsStats stats = display->stats();
  const std::string output = display->output_name();
  scene.renderer.reset();
  display.reset();

  // The same frame through the offscreen backend.
  auto offscreen = hal::open_offscreen_display({logical.width_px, logical.height_px, hal::EglPlatform::kSurfaceless});
  std::vector<std::uint8_t> reference(via_backend.size());
  if (!offscreen) {
    result.fail("offscreen: " + offscreen.error().message);
  } else {
    Scene ref;
    if (Status s = ref.open(); !s) result.fail(s.error().message);
    else if (Status d = ref.draw(args.capture_frame, **offscreen); !d) result.fail(d.error().message);
    else {
      (void)(*offscreen)->present();
      (void)(*offscreen)->read_pixels(reference);
    }
  }
  const Comparison backend_cmp = compare_rgb(via_backend, reference, args.tolerance);
  const Comparison dumb_cmp = compare_rgb(via_dumb, reference, args.tolerance);
  const long allowed = backend_cmp.pixels / 1000;  // 0.1 % of the pixels
  if (backend_cmp.over_tolerance > allowed) result.fail("read_pixels differs from offscreen");
  if (dumb_cmp.over_tolerance > allowed) result.fail("scanout differs from offscreen");
  if (stats.first_flip_ns < 0) result.fail("no flip completed");
  const int shown_frames = args.frames - static_cast<int>(stats.frames_dropped_outage);
  if (check_order && distinct_seen < shown_frames / 2) result.fail("too few distinct frames on screen");
  if (args.unplug_at >= 0 && (stats.outages < 1 || stats.modesets < 2))
    result.fail("hotplug not seen or not recovered");
  if (args.steal_master_at >= 0 && stats.modesets < 2) result.fail("master not regained");
  if (stats.atomic != (args.display.api != hal::KmsApi::kLegacy)) result.fail("wrong API in use");
  std::printf(
      "VMTEST %s %s output=\"%s\" frames=%llu flips_requested=%llu flips_completed=%llu "
      "flips_missed=%llu outages=%llu modesets=%llu hotplug_events=%llu dropped_outage=%llu "
      "outage_ms=%.1f first_flip_since_boot_ms=%.0f start_to_first_flip_ms=%.1f "
      "open_ms=%.1f renderer_ms=%.1f frame_ms_mean=%.1f distinct_frames_seen=%d lagging=%d "
      "readback_max_diff=%d readback_over_tol=%ld scanout_max_diff=%d scanout_over_tol=%ld "
      "pixels=%ld steady_frames=%ld present_ms_mean=%.2f present_mallocs_per_frame=%.2f "
      "draw_mallocs_per_frame=%.1f%s%s\n",
      args.name.c_str(), result.ok ? "PASS" : "FAIL", output.c_str(), (unsigned long long)stats.frames_presented,
      (unsigned long long)stats.flips_requested, (unsigned long long)stats.flips_completed,
      (unsigned long long)stats.flips_missed, (unsigned long long)stats.outages, (unsigned long long)stats.modesets,
      (unsigned long long)stats.hotplug_events, (unsigned long long)stats.frames_dropped_outage, stats.outage_ns / 1e6,
      stats.first_flip_ns / 1e6, (stats.first_flip_ns - start_ns) / 1e6, (opened_ns - start_ns) / 1e6,
      (renderer_ns - opened_ns) / 1e6, frame_ns_sum / 1e6 / std::max(1, args.frames), distinct_seen, lagging,
      backend_cmp.max_diff, backend_cmp.over_tolerance, dumb_cmp.max_diff, dumb_cmp.over_tolerance, backend_cmp.pixels,
      present_frames, present_frames ? present_ns_sum / 1e6 / present_frames : 0.0,
      present_frames ? double(present_mallocs) / present_frames : 0.0,
      draw_frames ? double(draw_mallocs) / draw_frames : 0.0, result.ok ? "" : " why=", result.failures.c_str());
  return result.ok ? 0 : 1;
}

}  // namespace
}  // namespace kiosk::vmtest

int main(int argc, char** argv) {
  kiosk::vmtest::Args args;
  if (!kiosk::vmtest::parse(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: kms_vm_check [--name N] [--api auto|atomic|legacy] [--device D] "
                 "[--connector C] [--mode WxH@R] [--rotation 0|90|180|270] [--mirror] "
                 "[--frames N] [--capture K] [--unplug-at F [--unplug-frames N]] "
                 "[--steal-master-at F [--steal-frames N]] [--verbose] | "
                 "--list-outputs\n");
    return 2;
  }
  return kiosk::vmtest::run(args);
}
