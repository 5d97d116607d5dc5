// The presentation state machine of the KMS backend, over the KmsIo seam:
//   first present      modeset with the first frame (blocking: on screen when it returns)
//   each present       wait for the previous flip at most one refresh, swap, lock the new
//                      front buffer and request its flip; if the previous one is still pending
//                      the new frame is dropped and counted as a missed flip (never queued)
//   flip event         the buffer it replaced is released (double buffering: one on screen,
//                      at most one pending)
//   hotplug            the connector gone: outage (frames rendered and dropped, the loop keeps
//                      its period); back with a mode of the surface's size: modeset again
//   lost master        a flip or modeset answering EACCES/EPERM: outage, drmSetMaster retried
//                      at most every kRetryNs (first at once), then modeset again; a flip
//                      or modeset failing otherwise (EINVAL...) retries the modeset as often
// Nothing here allocates per frame; probing (on a hotplug event) does.
#pragma once

#include <cstdint>
#include <string>

#include "hal/display_kms/kms_display.hpp"
#include "hal/display_kms/kms_io.hpp"
#include "hal/display_kms/output_pick.hpp"

namespace kiosk::hal::kms {

enum class OutputState {
  kNeedModeset,  // next frame goes on screen by a modeset
  kActive,       // flipping
  kOutage,       // no usable output: frames are dropped
};

enum class OutageCause { kNone, kDisconnected, kMasterLost, kFlipFailed, kNoMode };

class KmsPresenter {
 public:
  static constexpr std::int64_t kRetryNs = 500'000'000;

  // `output` was picked on the device at open; `request` is what the board asked for, used to
  // pick the mode again after a hotplug (the surface's size must stay the same).
  KmsPresenter(KmsIo& io, OutputChoice output, ModeRequest request);

  // One frame: the GL frame is finished; swap and show it. Errors only for EGL/GBM failures;
  // outages and missed flips are counted, not returned.
  Status present();

  const KmsStats& stats() const { return stats_; }
  // The same in hal::Display's terms; an outage still going on counts up to now.
  DisplayStats display_stats() const;
  OutputState state() const { return state_; }
  OutageCause outage_cause() const { return cause_; }
  const OutputChoice& output() const { return output_; }
  // The buffer being scanned out (null before the first modeset).
  ScanoutBuffer on_screen() const { return on_screen_; }
  // Why the last outage began or the last recovery failed, for logs (empty: none).
  const std::string& last_problem() const { return last_problem_; }
  // Waits for a pending flip and releases what it replaced (before closing or reading back).
  void settle();

 private:
  void handle_hotplug(int events);
  void modeset_with(ScanoutBuffer buffer);
  bool wait_previous_flip();  // false: still pending after one refresh
  void flip_with(ScanoutBuffer buffer);
  void complete_flip(std::int64_t completed_ns);
  void enter_outage(OutageCause cause, int error);
  void leave_outage();
  void retry_output();
  int refresh_timeout_ms() const;

  KmsIo& io_;
  OutputChoice output_;
  ModeRequest request_;
  OutputState state_ = OutputState::kNeedModeset;
  OutageCause cause_ = OutageCause::kNone;
  ScanoutBuffer on_screen_;
  ScanoutBuffer pending_;
  bool seen_disconnected_ = false;
  std::int64_t outage_start_ns_ = 0;
  std::int64_t last_retry_ns_ = 0;
  std::uint64_t outage_frames_ = 0;
  KmsStats stats_;
  std::string last_problem_;
};

const char* outage_cause_name(OutageCause cause);

}  // namespace kiosk::hal::kms
