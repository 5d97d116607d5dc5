#include "firmware/board/board_sim.hpp"

#include <algorithm>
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

// Ground truth and recordings: the scenario says where its "visitor" really is, and the sim
// speaker keeps everything it played.
class SimBoardChecks final : public BoardChecks {
 public:
  SimBoardChecks(std::shared_ptr<const hal::sim::Scenario> scenario, hal::sim::SimAudioSink* speaker)
      : scenario_(std::move(scenario)), speaker_(speaker) {
    for (const hal::sim::Person& person : scenario_->people)
      if (person.name == "visitor") truth_ = &person;
  }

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
  if (c.input_backend == "sim") {
    auto lines = hal::sim::SimInputLines::create(*scenario, line_names(c));
    if (!lines) return lines.error();
    board.lines = std::move(*lines);
  }
  if (c.depth_backend == "sim") {
    auto depth = hal::sim::SimDepthSource::create(*scenario, c.depth_intrinsics, c.depth_pose);
    if (!depth) return depth.error();
    board.depth = std::move(*depth);
  }
  if (c.audio_capture_backend == "sim") {
    auto mic = hal::sim::SimAudioSource::create(*scenario);
    if (!mic) return mic.error();
    board.microphone = std::move(*mic);
  }
  hal::sim::SimAudioSink* sim_speaker = nullptr;
  if (c.audio_playback_backend == "sim") {
    auto sink = std::make_unique<hal::sim::SimAudioSink>(kVoiceRateHz);
    sink->reserve_seconds(scenario->duration_s + 30);
    sim_speaker = sink.get();
    board.speaker = std::move(sink);
  }
  board.scripted_duration_s = scenario->duration_s;
  board.shared_by_backends = scenario;
  board.checks = std::make_unique<SimBoardChecks>(scenario, sim_speaker);
  return {};
}

}  // namespace kiosk::firmware
