#include "backends.hpp"

#include "audio_alsa.hpp"
#include "clock/monotonic_clock.hpp"
#include "clock/sim_clock.hpp"
#include "hal/display_offscreen.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_audio.hpp"
#include "sim/sim_depth_source.hpp"
#include "sim/sim_input_lines.hpp"
#include "systemd_notify/systemd_notifier.hpp"

namespace kiosk::firmware {
namespace {

constexpr int kVoiceRateHz = 22050;  // espeak-ng's rate: the speaker is opened for the guide's voice

bool uses_sim(const BoardConfig& b) {
  return b.input_backend == "sim" || b.depth_backend == "sim" || b.audio_capture_backend == "sim" ||
         b.audio_playback_backend == "sim";
}

Status open_sim_backends(ApplianceParts& p, const hal::sim::Scenario& scenario) {
  std::vector<std::string> names;
  for (const InputLineConfig& l : p.board.lines) names.push_back(l.name);
  auto lines = hal::sim::SimInputLines::create(scenario, names);
  if (!lines) return lines.error();
  p.lines = std::move(*lines);
  auto depth = hal::sim::SimDepthSource::create(scenario, p.board.depth_intrinsics, p.board.depth_pose);
  if (!depth) return depth.error();
  p.depth = std::move(*depth);
  if (p.board.audio_capture_backend == "sim") {
    auto mic = hal::sim::SimAudioSource::create(scenario);
    if (!mic) return mic.error();
    p.microphone = std::move(*mic);
  }
  if (p.board.audio_playback_backend == "sim") {
    auto sink = std::make_unique<hal::sim::SimAudioSink>(kVoiceRateHz);
    sink->reserve_seconds(scenario.duration_s + 30);
    p.speaker = std::move(sink);
  }
  return {};
}

// The board's ALSA microphone and speaker, where it names them.
Status open_alsa_audio(ApplianceParts& p) {
  const BoardConfig& b = p.board;
  if (b.audio_capture_backend == "alsa") {
    auto mic = hal::AlsaCapture::open({b.audio_capture_device, b.audio_capture_channels});
    if (!mic) return make_error(b.source.string() + ": audio.capture_device: " + mic.error().message);
    p.microphone = std::move(*mic);
  }
  if (b.audio_playback_backend == "alsa") {
    auto speaker = hal::open_alsa_playback({b.audio_playback_device, kVoiceRateHz});
    if (!speaker) return make_error(b.source.string() + ": audio.playback_device: " + speaker.error().message);
    p.speaker = std::move(*speaker);
  }
  return {};
}

}  // namespace

void open_clock_and_notifier(ApplianceParts& p) {
  if (p.options.fast) p.clock = std::make_unique<hal::SimClock>();
  else p.clock = std::make_unique<hal::MonotonicClock>();
  p.notifier = std::make_unique<hal::SystemdNotifier>();
}

Status open_display(ApplianceParts& p) {
  auto display = hal::open_offscreen_display({p.board.display_width_px, p.board.display_height_px,
                                              hal::EglPlatform::kSurfaceless});
  if (!display) return display.error();
  p.display = std::move(*display);
  return {};
}

Status open_sensors_and_sound(ApplianceParts& p) {
  if (uses_sim(p.board)) {
    if (p.options.scenario.empty())
      return make_error(p.board.source.string() + ": board \"" + p.board.name +
                        "\" has sim backends: give the visit to simulate with --scenario FILE");
    auto scenario = hal::sim::load_scenario(p.options.scenario);
    if (!scenario) return scenario.error();
    auto kept = std::make_shared<hal::sim::Scenario>(std::move(*scenario));
    p.sim_scenario = kept;
    for (const hal::sim::Person& person : kept->people)
      if (person.name == "visitor") p.truth_person = &person;
    if (Status s = open_sim_backends(p, *kept); !s) return s;
    if (!p.options.duration_s) p.duration_ns = static_cast<std::int64_t>(kept->duration_s * 1e9);
  }
  if (Status s = open_alsa_audio(p); !s) return s;
  if (p.options.duration_s) p.duration_ns = static_cast<std::int64_t>(*p.options.duration_s * 1e9);
  return {};
}

}  // namespace kiosk::firmware
