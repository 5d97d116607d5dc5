#include "hal/display_kms/kms_presenter.hpp"

#include <cerrno>
#include <cstring>

namespace kiosk::hal::kms {
namespace {

bool is_master_error(int error) { return error == -EACCES || error == -EPERM; }

}  // namespace

const char* outage_cause_name(OutageCause cause) {
  switch (cause) {
    case OutageCause::kNone:
      return "none";
    case OutageCause::kDisconnected:
      return "connector disconnected";
    case OutageCause::kMasterLost:
      return "DRM master lost";
    case OutageCause::kFlipFailed:
      return "flip or modeset failed";
    case OutageCause::kNoMode:
      return "no mode of the surface's size";
  }
  return "?";
}

KmsPresenter::KmsPresenter(KmsIo& io, OutputChoice output, ModeRequest request)
    : io_(io), output_(std::move(output)), request_(request) {}

int KmsPresenter::refresh_timeout_ms() const {
  const int hz = output_.mode.refresh_hz > 0 ? output_.mode.refresh_hz : 60;
  return (1000 + hz - 1) / hz;  // one refresh, rounded up
}

Status KmsPresenter::present() {
  ++stats_.frames_presented;
  if (const int events = io_.take_hotplug_events(); events > 0) handle_hotplug(events);
  // The previous flip first, so at most two buffers are locked once this frame is queued.
  const bool previous_still_pending = state_ == OutputState::kActive && !wait_previous_flip();
  if (Status s = io_.swap_buffers(); !s) return s;
  auto locked = io_.lock_front_buffer();
  if (!locked) return locked.error();
  const ScanoutBuffer buffer = *locked;
  switch (state_) {
    case OutputState::kOutage:
      io_.release_buffer(buffer);
      ++stats_.frames_dropped_outage;
      ++outage_frames_;
      retry_output();
      break;
    case OutputState::kNeedModeset:
      modeset_with(buffer);
      break;
    case OutputState::kActive:
      if (previous_still_pending) {
        ++stats_.flips_missed;  // the previous frame is still queued: drop this one
        io_.release_buffer(buffer);
      } else {
        flip_with(buffer);
      }
      break;
  }
  return {};
}

bool KmsPresenter::wait_previous_flip() {
  if (!pending_) return true;
  std::int64_t completed_ns = 0;
  const int r = io_.wait_flip(refresh_timeout_ms(), &completed_ns);
  if (r == 1) complete_flip(completed_ns);
  if (r < 0) enter_outage(is_master_error(r) ? OutageCause::kMasterLost : OutageCause::kFlipFailed, r);
  return r != 0;
}

void KmsPresenter::flip_with(ScanoutBuffer buffer) {
  const int r = io_.request_flip(buffer.fb_id);
  if (r == 0) {
    ++stats_.flips_requested;
    pending_ = buffer;
    return;
  }
  io_.release_buffer(buffer);
  if (r == -EBUSY) {
    ++stats_.flips_missed;
    return;
  }
  enter_outage(is_master_error(r) ? OutageCause::kMasterLost : OutageCause::kFlipFailed, r);
}

void KmsPresenter::complete_flip(std::int64_t completed_ns) {
  if (on_screen_) io_.release_buffer(on_screen_);
  on_screen_ = pending_;
  pending_ = {};
  ++stats_.flips_completed;
  stats_.on_screen = true;
  if (stats_.first_flip_ns < 0) stats_.first_flip_ns = completed_ns;
}

void KmsPresenter::modeset_with(ScanoutBuffer buffer) {
  settle();  // a flip still in flight would complete after the modeset and confuse the count
  ++stats_.flips_requested;
  const int r = io_.modeset(output_, buffer.fb_id);
  if (r != 0) {
    io_.release_buffer(buffer);
    enter_outage(is_master_error(r) ? OutageCause::kMasterLost : OutageCause::kFlipFailed, r);
    return;
  }
  // A modeset replaces whatever was on screen or pending.
  if (pending_) io_.release_buffer(pending_);
  if (on_screen_) io_.release_buffer(on_screen_);
  pending_ = {};
  on_screen_ = buffer;
  ++stats_.modesets;
  ++stats_.flips_completed;
  stats_.on_screen = true;
  if (stats_.first_flip_ns < 0) stats_.first_flip_ns = io_.now_ns();
  seen_disconnected_ = false;
  state_ = OutputState::kActive;
  if (cause_ != OutageCause::kNone) leave_outage();
}

void KmsPresenter::enter_outage(OutageCause cause, int error) {
  if (cause_ == OutageCause::kNone) {  // counted once, however many retries fail
    ++stats_.outages;
    outage_start_ns_ = io_.now_ns();
    outage_frames_ = 0;
  }
  state_ = OutputState::kOutage;
  cause_ = cause;
  stats_.on_screen = false;
  last_problem_ = output_.connector_name + ": " + outage_cause_name(cause);
  if (error != 0) last_problem_ += std::string(" (") + std::strerror(-error) + ")";
}

void KmsPresenter::leave_outage() {
  stats_.outage_ns += io_.now_ns() - outage_start_ns_;
  cause_ = OutageCause::kNone;
  outage_frames_ = 0;
}

void KmsPresenter::retry_output() {
  // A connector that is gone or has no fitting mode waits for the next uevent.
  if (cause_ != OutageCause::kMasterLost && cause_ != OutageCause::kFlipFailed) return;
  const std::int64_t now = io_.now_ns();
  if (outage_frames_ > 1 && now - last_retry_ns_ < kRetryNs) return;
  last_retry_ns_ = now;
  // Another master may have changed the CRTC meanwhile: modeset, not flip.
  if (cause_ == OutageCause::kFlipFailed || io_.set_master() == 0) state_ = OutputState::kNeedModeset;
}

void KmsPresenter::handle_hotplug(int events) {
  stats_.hotplug_events += static_cast<std::uint64_t>(events);
  auto device = io_.probe();
  if (!device) {
    last_problem_ = device.error().message;
    return;
  }
  const Connector* ours = nullptr;
  for (const Connector& c : device->connectors)
    if (c.id == output_.connector_id || c.name == output_.connector_name) ours = &c;
  if (ours == nullptr || !ours->connected || ours->modes.empty()) {
    seen_disconnected_ = true;
    settle();
    if (state_ != OutputState::kOutage || cause_ != OutageCause::kMasterLost)
      enter_outage(OutageCause::kDisconnected, 0);
    return;
  }
  // Connected. Several events in one drain may hide an unplug and replug: modeset anyway.
  const bool flapped = seen_disconnected_ || events > 1;
  if (state_ == OutputState::kOutage && cause_ == OutageCause::kMasterLost) return;
  if (state_ == OutputState::kActive && !flapped) return;
  // The surface keeps its size: the same size again, at the asked (or any) refresh.
  ModeRequest same_size{output_.mode.width_px, output_.mode.height_px, request_.refresh_hz};
  auto mode = pick_mode(*ours, same_size);
  if (!mode) mode = pick_mode(*ours, {same_size.width_px, same_size.height_px, 0});
  if (!mode) {
    enter_outage(OutageCause::kNoMode, 0);
    last_problem_ = mode.error().message;
    return;
  }
  output_.mode = *mode;
  output_.connector_id = ours->id;
  state_ = OutputState::kNeedModeset;
}

DisplayStats KmsPresenter::display_stats() const {
  DisplayStats d;
  d.frames_presented = stats_.frames_presented;
  d.frames_shown = stats_.flips_completed;
  d.flips_missed = stats_.flips_missed;
  d.frames_dropped_outage = stats_.frames_dropped_outage;
  d.outages = stats_.outages;
  d.outage_ns = stats_.outage_ns + (cause_ != OutageCause::kNone ? io_.now_ns() - outage_start_ns_ : 0);
  d.first_shown_ns = stats_.first_flip_ns;
  d.on_screen = stats_.on_screen;
  return d;
}

void KmsPresenter::settle() {
  if (!pending_) return;
  std::int64_t completed_ns = 0;
  if (io_.wait_flip(refresh_timeout_ms() * 2, &completed_ns) == 1) {
    complete_flip(completed_ns);
  } else {
    io_.release_buffer(pending_);  // the event will not come (output gone): forget it
    pending_ = {};
  }
}

}  // namespace kiosk::hal::kms
