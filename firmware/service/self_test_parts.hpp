// The self-test's measures, one per device, each stepped once a frame on the test's clock and
// written into the SelfTestReport at the end: the speaker's tone, the microphone's level over a
// window, the depth sensor's frames through the tracker (the nearest person), the input lines'
// edges. Not the tick: these allocate as they like (buffers are still made once).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "firmware/service/self_test_report.hpp"
#include "hal/audio.hpp"
#include "hal/depth_source.hpp"
#include "hal/input_lines.hpp"
#include "tracking/tracker.hpp"

namespace kiosk::firmware {

// When each part is measured, in seconds from the test's start.
struct SelfTestTimes {
  double window_s = 4.0;  // the test pattern on the wall, depth and lines watched throughout
  double tone_hz = 1000, tone_s = 1.0, tone_peak = 0.25;  // the tone from t = 0 (peak: of full scale)
  double mic_from_s = 1.25, mic_to_s = 2.25;              // after the tone: the room, not the speaker
};

// A sine of `hz` for `seconds` at `peak` (of full scale), faded in and out over 10 ms (no click).
std::vector<std::int16_t> make_tone(int rate_hz, double hz, double seconds, double peak);

// RMS and peak of 16-bit samples in dBFS (20 log10 of the value over 32768; -inf: all zero).
class LevelMeter {
 public:
  void add(std::int16_t s);
  void reset() { sum_squares_ = 0, peak_ = 0, count_ = 0; }
  double rms_dbfs() const;
  double peak_dbfs() const;
  std::uint64_t samples() const { return count_; }

 private:
  double sum_squares_ = 0;
  int peak_ = 0;
  std::uint64_t count_ = 0;
};

// Below this RMS a microphone is taken to be dead or muted (a real one hears its own noise).
inline constexpr double kSilentMicDbfs = -80.0;

class MicrophoneCheck {
 public:
  MicrophoneCheck(hal::AudioSource& mic, std::int64_t from_ns, std::int64_t to_ns);
  // Reads what has been captured up to now_ns; the samples stamped inside the window are measured.
  void step(std::int64_t now_ns);
  double live_dbfs() const { return live_dbfs_; }  // the last read's RMS (the wall's level bar)
  bool measured() const { return done_; }
  void finish(SelfTestReport& report) const;

 private:
  hal::AudioSource* mic_;
  std::int64_t from_ns_, to_ns_;
  std::vector<std::int16_t> buffer_;
  LevelMeter window_;
  double live_dbfs_ = -HUGE_VAL;
  bool done_ = false;
  std::string error_;
};

class DepthCheck {
 public:
  static Result<std::unique_ptr<DepthCheck>> create(hal::DepthSource& depth, const tracking::TrackerSettings& s);
  // One frame (waiting at most until deadline_ns); t_s: seconds into the test.
  void step(std::int64_t now_ns, std::int64_t deadline_ns, double t_s);
  bool learning() const { return !tracker_.estimate().background_ready; }
  const std::optional<PersonSeen>& person() const { return person_; }
  void finish(SelfTestReport& report) const;

 private:
  DepthCheck(hal::DepthSource& depth, tracking::Tracker tracker, const tracking::TrackerSettings& s);

  hal::DepthSource* depth_;
  tracking::Tracker tracker_;
  tracking::InteractionZone zone_;
  tracking::DepthImage image_;
  std::optional<PersonSeen> person_;
  std::uint64_t frames_ = 0, errors_ = 0;
  std::string last_error_;
};

class ButtonsCheck {
 public:
  explicit ButtonsCheck(hal::InputLines& lines);
  void step(std::int64_t now_ns);
  std::string changed_lines() const;  // "select, presence": the lines with edges so far
  void finish(SelfTestReport& report) const;

 private:
  hal::InputLines* lines_;
  std::vector<int> edges_;  // per line
  std::vector<hal::LineEvent> events_;
  std::string error_;
};

}  // namespace kiosk::firmware
