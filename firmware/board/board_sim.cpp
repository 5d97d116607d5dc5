#include "firmware/board/board_sim.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "firmware/board/voice_rate.hpp"
#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_audio.hpp"
#include "hal/sim/sim_depth_source.hpp"
#include "hal/sim/sim_input_lines.hpp"
#include "hal/sim/sim_output_lines.hpp"

namespace kiosk::firmware {
namespace {

// The scenario's t = 0 is the loop's first period (Appliance::run's start_ns, once the guide is
// ready for visitors), on whatever clock the board has: a simulated clock starts at 0,
// CLOCK_MONOTONIC at the machine's uptime. Each sim backend is handed the clock's times less
// shift_ns() and hands its own times back plus it, so that edges, frames and samples carry the
// clock's times, as a real backend's do. Until the loop starts (the first frame, the workers'
// first reads) the script stands a second before its start: no one there, no edge, no sample.
// Set once; an atomic, as the depth and speech workers read it.
class ScriptOrigin {
 public:
  void start(std::int64_t start_ns) { origin_ns_.store(start_ns, std::memory_order_release); }
  std::int64_t shift_ns(std::int64_t now_ns) const {
    const std::int64_t origin = origin_ns_.load(std::memory_order_acquire);
    return origin == kNotStarted ? now_ns + 1'000'000'000 : origin;
  }

 private:
  static constexpr std::int64_t kNotStarted = std::numeric_limits<std::int64_t>::min();
  std::atomic<std::int64_t> origin_ns_{kNotStarted};
};

class ScriptedLines final : public hal::InputLines {
 public:
  ScriptedLines(std::unique_ptr<hal::sim::SimInputLines> lines, std::shared_ptr<const ScriptOrigin> origin)
      : lines_(std::move(lines)), origin_(std::move(origin)) {}
  std::span<const std::string> names() const override { return lines_->names(); }
  Result<std::size_t> poll(std::int64_t now_ns, std::span<hal::LineEvent> out) override {
    const std::int64_t shift = origin_->shift_ns(now_ns);
    auto n = lines_->poll(now_ns - shift, out);
    if (n)
      for (std::size_t i = 0; i < *n; ++i) out[i].timestamp_ns += shift;
    return n;
  }

 private:
  std::unique_ptr<hal::sim::SimInputLines> lines_;
  std::shared_ptr<const ScriptOrigin> origin_;
};

class ScriptedDepth final : public hal::DepthSource {
 public:
  ScriptedDepth(std::unique_ptr<hal::sim::SimDepthSource> depth, std::shared_ptr<const ScriptOrigin> origin)
      : depth_(std::move(depth)), origin_(std::move(origin)) {}
  tracking::DepthIntrinsics intrinsics() const override { return depth_->intrinsics(); }
  tracking::SensorPose pose() const override { return depth_->pose(); }
  Result<bool> read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) override {
    const std::int64_t shift = origin_->shift_ns(now_ns);
    auto got = depth_->read_frame(now_ns - shift, deadline_ns - shift, out);
    if (got && *got) out.timestamp_ns += shift;
    return got;
  }

 private:
  std::unique_ptr<hal::sim::SimDepthSource> depth_;
  std::shared_ptr<const ScriptOrigin> origin_;
};

class ScriptedMicrophone final : public hal::AudioSource {
 public:
  ScriptedMicrophone(std::unique_ptr<hal::sim::SimAudioSource> mic, std::shared_ptr<const ScriptOrigin> origin)
      : mic_(std::move(mic)), origin_(std::move(origin)) {}
  Result<std::size_t> read(std::int64_t now_ns, std::int64_t deadline_ns, std::span<std::int16_t> out,
                           std::int64_t* first_sample_ns) override {
    const std::int64_t shift = origin_->shift_ns(now_ns);
    auto n = mic_->read(now_ns - shift, deadline_ns - shift, out, first_sample_ns);
    if (n && first_sample_ns) *first_sample_ns += shift;
    return n;
  }

 private:
  std::unique_ptr<hal::sim::SimAudioSource> mic_;
  std::shared_ptr<const ScriptOrigin> origin_;
};

// The recording's sample 0 is the script's t = 0 (a real clock's absolute time would place the
// first sentence hours into the WAV).
class ScriptedSpeaker final : public hal::AudioSink {
 public:
  ScriptedSpeaker(std::unique_ptr<hal::sim::SimAudioSink> sink, std::shared_ptr<const ScriptOrigin> origin)
      : sink_(std::move(sink)), origin_(std::move(origin)) {}
  int rate_hz() const override { return sink_->rate_hz(); }
  Status play(std::int64_t start_ns, std::span<const std::int16_t> samples) override {
    return sink_->play(std::max<std::int64_t>(0, start_ns - origin_->shift_ns(start_ns)), samples);
  }
  void stop(std::int64_t now_ns) override {
    sink_->stop(std::max<std::int64_t>(0, now_ns - origin_->shift_ns(now_ns)));
  }
  hal::sim::SimAudioSink& recording() { return *sink_; }

 private:
  std::unique_ptr<hal::sim::SimAudioSink> sink_;
  std::shared_ptr<const ScriptOrigin> origin_;
};

// Ground truth and recordings: the scenario says where its "visitor" really is, and the sim
// speaker keeps everything it played.
class SimBoardChecks final : public BoardChecks {
 public:
  SimBoardChecks(std::shared_ptr<const hal::sim::Scenario> scenario, std::shared_ptr<ScriptOrigin> origin,
                 hal::sim::SimAudioSink* speaker)
      : scenario_(std::move(scenario)), origin_(std::move(origin)), speaker_(speaker) {
    for (const hal::sim::Person& person : scenario_->people)
      if (person.name == "visitor") truth_ = &person;
  }

  void script_starts(std::int64_t start_ns) override { origin_->start(start_ns); }

  // Only on ticks when the visitor has stood still for half a second (walking adds the
  // smoothing's lag, which is not an error of the tracker).
  void tracked(double now_s, const VisitorSnapshot& visitor) override {
    if (!truth_ || !visitor.present) return;
    Eigen::Vector2f now_xz, before_xz;
    if (!hal::sim::person_floor_at(*truth_, now_s, &now_xz) ||
        !hal::sim::person_floor_at(*truth_, now_s - 0.5, &before_xz) || (now_xz - before_xz).norm() > 0.005f)
      return;
    const double cm = 100.0 * (Eigen::Vector2f(visitor.x_m, visitor.z_m) - now_xz).norm();
    ++truth_stats_.samples;
    truth_stats_.error_sum_cm += cm;
    truth_stats_.error_max_cm = std::max(truth_stats_.error_max_cm, cm);
  }

  TrackingTruth tracking_truth() const override { return truth_stats_; }

  const std::filesystem::path* bundle_due(double now_s) override {
    if (next_bundle_ >= scenario_->bundles.size() || scenario_->bundles[next_bundle_].at_s > now_s) return nullptr;
    return &scenario_->bundles[next_bundle_++].bundle;
  }
  bool delivers_bundles() const override { return !scenario_->bundles.empty(); }

  Status save_recordings(const std::filesystem::path& dir) override {
    if (!speaker_ || dir.empty()) return {};
    return speaker_->save((dir / "voice.wav").string());
  }

 private:
  std::shared_ptr<const hal::sim::Scenario> scenario_;
  std::shared_ptr<ScriptOrigin> origin_;
  hal::sim::SimAudioSink* speaker_;
  const hal::sim::Person* truth_ = nullptr;
  TrackingTruth truth_stats_;
  std::size_t next_bundle_ = 0;  // scenario_->bundles delivered so far
};

std::vector<std::string> line_names(const BoardConfig& config) {
  std::vector<std::string> names;
  for (const InputLineConfig& l : config.lines) names.push_back(l.name);
  return names;
}

std::vector<std::string> output_names(const BoardConfig& config) {
  std::vector<std::string> names;
  for (const OutputLineConfig& o : config.outputs) names.push_back(o.name);
  return names;
}

}  // namespace

void open_sim_outputs(Board& board) {
  board.outputs = std::make_unique<hal::sim::SimOutputLines>(output_names(board.config));
}

bool board_uses_sim(const BoardConfig& b) {
  return b.input_backend == "sim" || b.depth_backend == "sim" || b.audio_capture_backend == "sim" ||
         b.audio_playback_backend == "sim";
}

Status open_sim_devices(Board& board, const std::filesystem::path& scenario_file) {
  const BoardConfig& c = board.config;
  if (scenario_file.empty())
    return make_error(c.source.string() + ": board \"" + c.name +
                      "\" has sim backends: give the visit to simulate with --scenario FILE");
  auto loaded = hal::sim::load_scenario(scenario_file);
  if (!loaded) return loaded.error();
  auto scenario = std::make_shared<const hal::sim::Scenario>(std::move(*loaded));
  auto origin = std::make_shared<ScriptOrigin>();
  if (c.input_backend == "sim") {
    auto lines = hal::sim::SimInputLines::create(*scenario, line_names(c));
    if (!lines) return lines.error();
    board.lines = std::make_unique<ScriptedLines>(std::move(*lines), origin);
  }
  if (c.depth_backend == "sim") {
    auto depth = hal::sim::SimDepthSource::create(*scenario, c.depth_intrinsics, c.depth_pose);
    if (!depth) return depth.error();
    board.depth = std::make_unique<ScriptedDepth>(std::move(*depth), origin);
  }
  if (c.audio_capture_backend == "sim") {
    auto mic = hal::sim::SimAudioSource::create(*scenario);
    if (!mic) return mic.error();
    board.microphone = std::make_unique<ScriptedMicrophone>(std::move(*mic), origin);
  }
  hal::sim::SimAudioSink* sim_speaker = nullptr;
  if (c.audio_playback_backend == "sim") {
    auto sink = std::make_unique<hal::sim::SimAudioSink>(kVoiceRateHz);
    sink->reserve_seconds(scenario->duration_s + 30);
    auto speaker = std::make_unique<ScriptedSpeaker>(std::move(sink), origin);
    sim_speaker = &speaker->recording();
    board.speaker = std::move(speaker);
  }
  board.scripted_duration_s = scenario->duration_s;
  board.shared_by_backends = scenario;
  board.checks = std::make_unique<SimBoardChecks>(scenario, origin, sim_speaker);
  return {};
}

}  // namespace kiosk::firmware
