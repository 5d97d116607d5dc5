#include "firmware/service/self_test_parts.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace kiosk::firmware {
namespace {

constexpr double kSampleNs = 1e9 / hal::kCaptureRateHz;

double dbfs_of(double value) { return value > 0 ? 20.0 * std::log10(value / 32768.0) : -HUGE_VAL; }

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

}  // namespace

std::vector<std::int16_t> make_tone(int rate_hz, double hz, double seconds, double peak) {
  const auto n = static_cast<std::size_t>(std::max(0.0, seconds * rate_hz));
  const double fade = 0.010 * rate_hz;
  std::vector<std::int16_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double edge = std::min({1.0, static_cast<double>(i) / fade, static_cast<double>(n - 1 - i) / fade});
    const double v = peak * edge * std::sin(2.0 * std::numbers::pi * hz * static_cast<double>(i) / rate_hz);
    out[i] = static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0, 1.0) * 32767.0));
  }
  return out;
}

void LevelMeter::add(std::int16_t s) {
  sum_squares_ += static_cast<double>(s) * s;
  peak_ = std::max(peak_, std::abs(static_cast<int>(s)));
  ++count_;
}

double LevelMeter::rms_dbfs() const {
  return count_ ? dbfs_of(std::sqrt(sum_squares_ / static_cast<double>(count_))) : -HUGE_VAL;
}
double LevelMeter::peak_dbfs() const { return dbfs_of(peak_); }

MicrophoneCheck::MicrophoneCheck(hal::AudioSource& mic, std::int64_t from_ns, std::int64_t to_ns)
    : mic_(&mic), from_ns_(from_ns), to_ns_(to_ns), buffer_(hal::kCaptureRateHz) {}

void MicrophoneCheck::step(std::int64_t now_ns) {
  if (!error_.empty()) return;
  std::int64_t first_ns = 0;
  auto n = mic_->read(now_ns, now_ns, buffer_, &first_ns);
  if (!n) {
    error_ = n.error().message;
    return;
  }
  LevelMeter live;
  for (std::size_t i = 0; i < *n; ++i) {
    const auto at_ns = first_ns + static_cast<std::int64_t>(static_cast<double>(i) * kSampleNs);
    live.add(buffer_[i]);
    if (at_ns >= from_ns_ && at_ns < to_ns_) window_.add(buffer_[i]);
  }
  if (*n) live_dbfs_ = live.rms_dbfs();
  done_ = done_ || now_ns >= to_ns_;
}

void MicrophoneCheck::finish(SelfTestReport& r) const {
  r.mic_rms_dbfs = window_.rms_dbfs();
  r.mic_peak_dbfs = window_.peak_dbfs();
  r.mic_seconds = static_cast<double>(window_.samples()) / hal::kCaptureRateHz;
  const double window_s = static_cast<double>(to_ns_ - from_ns_) * 1e-9;
  if (!error_.empty()) return r.microphone.failed(error_);
  if (window_.samples() == 0) return r.microphone.failed(format("no samples captured in %.2f s", window_s));
  if (r.mic_seconds < 0.5 * window_s)
    return r.microphone.failed(format("only %.2f s of audio in %.2f s (samples lost)", r.mic_seconds, window_s));
  if (!std::isfinite(r.mic_rms_dbfs))
    return r.microphone.failed(
        format("silent: every sample of %.2f s is 0 (muted, unplugged or dead?)", r.mic_seconds));
  if (r.mic_rms_dbfs < kSilentMicDbfs)
    return r.microphone.failed(
        format("silent: %.1f dBFS RMS, below %.0f dBFS (muted, unplugged or dead?)", r.mic_rms_dbfs, kSilentMicDbfs));
  r.microphone.ok(format("%.1f dBFS RMS, %.1f dBFS peak over %.2f s", r.mic_rms_dbfs, r.mic_peak_dbfs, r.mic_seconds));
}

Result<std::unique_ptr<DepthCheck>> DepthCheck::create(hal::DepthSource& depth, const tracking::TrackerSettings& s) {
  auto tracker = tracking::Tracker::create(s, depth.intrinsics(), depth.pose());
  if (!tracker) return tracker.error();
  return std::unique_ptr<DepthCheck>(new DepthCheck(depth, std::move(*tracker), s));
}

DepthCheck::DepthCheck(hal::DepthSource& depth, tracking::Tracker tracker, const tracking::TrackerSettings& s)
    : depth_(&depth), tracker_(std::move(tracker)), zone_(s.zone) {
  image_.allocate(depth.intrinsics());
}

void DepthCheck::step(std::int64_t now_ns, std::int64_t deadline_ns, double t_s) {
  auto got = depth_->read_frame(now_ns, deadline_ns, image_);
  if (!got) {
    ++errors_;
    last_error_ = got.error().message;
    return;
  }
  if (!*got) return;
  ++frames_;
  tracker_.update(image_.view());
  const auto people = tracker_.people();
  if (people.empty()) return;
  // Nearest the board: the smallest z, in the zone or not.
  const auto nearest = std::min_element(
      people.begin(), people.end(), [](const auto& a, const auto& b) { return a.floor_xz_m.y() < b.floor_xz_m.y(); });
  person_ = PersonSeen{nearest->floor_xz_m.x(), nearest->floor_xz_m.y(), nearest->in_zone, t_s};
}

void DepthCheck::finish(SelfTestReport& r) const {
  r.depth_frames = frames_, r.depth_errors = errors_;
  r.person = person_;
  const std::string errors =
      errors_ ? format(", %.0f read errors", static_cast<double>(errors_)) + " (last: " + last_error_ + ")" : "";
  if (frames_ == 0)
    return r.depth.failed(format("no depth frame in %.1f s", r.window_s) + errors +
                          (depth_->connected() ? "" : "; " + depth_->problem()));
  if (tracker_.rejected_frames())
    return r.depth.failed(format("%.0f frames of another size than the sensor's intrinsics",
                                 static_cast<double>(tracker_.rejected_frames())));
  if (!tracker_.estimate().background_ready)
    return r.depth.failed(format("only %.0f frames: too few to learn the room", static_cast<double>(frames_)));
  const std::string frames = format("%.0f frames", static_cast<double>(frames_)) + errors;
  if (!person_) return r.depth.ok("nobody seen (" + frames + ")");
  r.depth.ok(format("person at x %.2f m, z %.2f m", person_->x_m, person_->z_m) +
             (person_->in_zone ? " (in the zone), " : " (outside the zone), ") + frames);
}

ButtonsCheck::ButtonsCheck(hal::InputLines& lines) : lines_(&lines), edges_(lines.names().size(), 0), events_(64) {}

void ButtonsCheck::step(std::int64_t now_ns) {
  if (!error_.empty()) return;
  for (;;) {
    auto n = lines_->poll(now_ns, events_);
    if (!n) {
      error_ = n.error().message;
      return;
    }
    for (std::size_t i = 0; i < *n; ++i)
      if (events_[i].line < edges_.size()) ++edges_[events_[i].line];
    if (*n < events_.size()) return;
  }
}

std::string ButtonsCheck::changed_lines() const {
  const auto names = lines_->names();
  std::string out;
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (edges_[i]) out += (out.empty() ? "" : ", ") + names[i];
  return out;
}

void ButtonsCheck::finish(SelfTestReport& r) const {
  const auto names = lines_->names();
  std::string changed;
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    if (!edges_[i]) continue;
    r.line_edges.emplace_back(names[i], edges_[i]);
    changed += (changed.empty() ? "" : ", ") + names[i] + " (" + std::to_string(edges_[i]) + " edges)";
  }
  if (!error_.empty()) return r.buttons.failed(error_);
  r.buttons.ok(
      std::to_string(names.size()) + (names.size() == 1 ? " line" : " lines") + " read; " +
      (changed.empty() ? "none changed (press a button during the test to see it here)" : "changed: " + changed));
}

}  // namespace kiosk::firmware
