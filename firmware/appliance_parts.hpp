// Inside the appliance: everything boot makes and the tick uses. Private to firmware/.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "appliance.hpp"
#include "frame_recorder.hpp"
#include "guide_scene.hpp"
#include "guide_voice.hpp"
#include "speech/destination_speech.hpp"
#include "speech/speech_worker.hpp"
#include "hal/audio.hpp"
#include "hal/clock.hpp"
#include "hal/display.hpp"
#include "hal/input_lines.hpp"
#include "hal/service_notifier.hpp"
#include "input/debouncer.hpp"
#include "planner/guide_player.hpp"
#include "render/renderer.hpp"
#include "sim/scenario.hpp"
#include "tick_loop.hpp"
#include "visitor_feed.hpp"

namespace kiosk::firmware {

// Which board line does what (-1: the board has no such line).
struct LineRoles {
  int up = -1, down = -1, select = -1, back = -1, talk = -1, presence = -1;
  std::vector<int> destination_of_line;  // "dest:<id>" lines: the destination index, else -1
};

struct ApplianceParts {
  ApplianceParts() = default;
  ApplianceParts(const ApplianceParts&) = delete;
  ApplianceParts& operator=(const ApplianceParts&) = delete;
  // Also on a failed boot: the workers are joined before anything they use goes.
  ~ApplianceParts() {
    if (visitor) visitor->stop();
    if (poster_loader.joinable()) poster_loader.join();
    if (speech_boot.joinable()) speech_boot.join();
    if (speech) speech->stop();
  }

  ApplianceOptions options;
  BoardConfig board;
  Content content;
  std::int64_t process_start_ns = 0;

  std::unique_ptr<hal::Clock> clock;
  std::unique_ptr<hal::InputLines> lines;
  std::unique_ptr<hal::DepthSource> depth;
  std::unique_ptr<hal::AudioSource> microphone;
  std::unique_ptr<hal::AudioSink> speaker;
  std::unique_ptr<hal::Display> display;
  std::unique_ptr<hal::ServiceNotifier> notifier;
  std::shared_ptr<hal::sim::Scenario> sim_scenario;  // the sim board's script
  const hal::sim::Person* truth_person = nullptr;      // the scenario's "visitor", for tracking checks

  LineRoles roles;
  std::unique_ptr<input::Debouncer> debouncer;
  std::array<hal::LineEvent, 64> raw_edges{};
  std::array<hal::LineEvent, 16> clean_edges{};
  bool presence_line = false;
  bool talk_held = false;

  std::unique_ptr<VisitorFeed> visitor;
  std::unique_ptr<planner::GuidePlayer> player;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<GuideScene> scene;
  std::unique_ptr<GuideStateMachine> machine;
  std::unique_ptr<StageTimer> timer;
  std::unique_ptr<TickLoop> loop;
  std::unique_ptr<FrameRecorder> recorder;
  std::thread poster_loader;
  std::unique_ptr<render::Image> poster;
  bool poster_uploaded = false;

  std::unique_ptr<GuideVoice> voice;
  // Speech: the recogniser is made on speech_boot (pocketsphinx takes ~0.2 s to load) and the
  // worker published through speech_ready; until then the kiosk is buttons only.
  std::thread speech_boot;
  std::unique_ptr<speech::SpeechWorker> speech;
  std::atomic<bool> speech_ready{false};
  std::string speech_error;

  RunReport report;
  std::int64_t duration_ns = 0;     // 0: forever
  std::int64_t start_ns = 0;        // the loop's first tick (clock time)
  bool was_explaining = false;
  Eigen::Vector3f default_visitor = {0.6f, 0.0f, 1.5f};
  std::int64_t last_ping_real_ns = 0;
};

// Started after the first frame (appliance_boot.cpp): the recogniser and its worker, and the
// printed map's image (decoded on its own thread, joined before the warm-up).
void start_speech(ApplianceParts& parts);
void start_poster_loader(ApplianceParts& parts);

}  // namespace kiosk::firmware
