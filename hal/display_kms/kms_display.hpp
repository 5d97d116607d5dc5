// The KMS display backend: the projector owned through DRM/KMS with no X or Wayland, as
// kmscube does it. A DRM device (named, or the first with a connected connector), master,
// a connector (named, or the first connected), a mode (asked for, or the preferred one), a
// GBM surface with an EGL window surface on it (GLES 3), and presentation by page flip:
// atomic modesetting where the driver has it, the legacy API otherwise (or forced).
// The projector's mounting (rotation, mirror) is applied in a final blit, never in runtime/.
// Hotplug (libudev DRM uevents) and a lost DRM master are survived without a restart: frames
// are dropped and counted while the output is away, and the modeset is re-run when it is back.
// See hal/display_kms/README.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "hal/display.hpp"

namespace kiosk::hal {

enum class KmsApi {
  kAuto,    // atomic when the driver offers DRM_CLIENT_CAP_ATOMIC, else legacy
  kAtomic,  // refuse to open without atomic modesetting
  kLegacy,  // drmModeSetCrtc + drmModePageFlip even where atomic exists
};

enum class Rotation { k0 = 0, k90 = 90, k180 = 180, k270 = 270 };

// How the projector hangs: the image the renderer draws (size()) is turned by `rotation`
// degrees clockwise and then, with `mirror`, flipped left-right on the projector (rear
// projection); a ceiling mount is rotation 180.
struct Mounting {
  Rotation rotation = Rotation::k0;
  bool mirror = false;
};

struct KmsDisplayOptions {
  std::string device;     // "/dev/dri/card0"; empty: the first card with a connected connector
  std::string connector;  // "HDMI-A-1", "Virtual-1"; empty: the first connected one
  int width_px = 0;       // 0 (all three): the connector's preferred mode
  int height_px = 0;
  int refresh_hz = 0;  // 0 with a size: the highest refresh of that size
  Mounting mounting;
  KmsApi api = KmsApi::kAuto;
};

// What the presentation has done so far; all counters since open.
struct KmsStats {
  std::uint64_t frames_presented = 0;       // present() calls
  std::uint64_t flips_requested = 0;        // page flips (or the first modeset) asked of the kernel
  std::uint64_t flips_completed = 0;        // flip events received (+ blocking modesets)
  std::uint64_t flips_missed = 0;           // frames dropped: the previous flip was still pending
  std::uint64_t frames_dropped_outage = 0;  // frames rendered while no output was usable
  std::uint64_t outages = 0;                // connector gone or master lost (each counted once)
  std::uint64_t modesets = 0;               // successful modesets (first one + after outages)
  std::uint64_t hotplug_events = 0;         // DRM change uevents seen for this card
  std::int64_t first_flip_ns = -1;          // CLOCK_MONOTONIC when the first frame was on screen
  std::int64_t outage_ns = 0;               // total time without an output
  bool on_screen = false;                   // a frame of ours is being scanned out now
  bool atomic = false;                      // the path in use
};

class KmsDisplay : public Display {
 public:
  virtual KmsStats stats() const = 0;
  // The connector, mode and API in use, e.g. "card0 Virtual-1 1280x800@75 atomic".
  virtual std::string output_name() const = 0;
};

// Board values to options (for board.toml's [display]); the error says what is accepted, and
// the caller prefixes the file, line and key.
Result<Rotation> kms_rotation_from_degrees(int degrees);    // 0, 90, 180, 270
Result<KmsApi> kms_api_from_name(const std::string& name);  // "auto", "atomic", "legacy"
// "1920x1080@60", "1920x1080" (highest refresh) or "preferred" into width/height/refresh.
Status kms_mode_from_text(const std::string& text, KmsDisplayOptions& options);

// Opens everything; an error names the device, connector or mode asked for and, when a
// connector is absent, lists the ones that exist.
Result<std::unique_ptr<KmsDisplay>> open_kms_display(const KmsDisplayOptions& options);

// Every DRM card the box sees, its connectors (status) and their modes, as text lines for
// `guide-appliance --list-outputs`. Needs no master.
Result<std::string> list_kms_outputs();

}  // namespace kiosk::hal
