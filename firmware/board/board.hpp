// A Board: the HAL handles that one board.toml names, opened, and nothing else. This is the
// one place in the firmware that knows which backend serves which interface (board_open.cpp
// picks them by the config's backend names); the Guide and the loop see only hal/ interfaces.
// A new backend (a depth sensor, a display, input lines) is added here and nowhere else.
//
// Opening happens in two halves so boot can run them side by side: the display (its GL context
// becomes current on the calling thread, which must be the tick's thread) and the devices
// (input lines, lamps, depth sensor, microphone, speaker).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "core/result.hpp"
#include "firmware/board/board_checks.hpp"
#include "firmware/board/board_config.hpp"
#include "hal/audio.hpp"
#include "hal/clock.hpp"
#include "hal/depth_source.hpp"
#include "hal/display.hpp"
#include "hal/input_lines.hpp"
#include "hal/output_lines.hpp"
#include "hal/service_notifier.hpp"

namespace kiosk::firmware {

struct BoardOptions {
  bool simulated_clock = false;    // --fast: ticks back to back on a simulated clock
  std::filesystem::path scenario;  // the sim board's script (required when a backend is "sim")
};

struct Board {
  BoardConfig config;
  // What the backends share and must outlive them (the sim board's scenario): first, so it
  // goes last.
  std::shared_ptr<const void> shared_by_backends;
  std::unique_ptr<hal::Clock> clock;
  std::unique_ptr<hal::ServiceNotifier> notifier;
  std::unique_ptr<hal::Display> display;
  std::unique_ptr<hal::InputLines> lines;
  std::unique_ptr<hal::OutputLines> outputs;  // null: the board has no lamps
  std::unique_ptr<hal::DepthSource> depth;
  std::unique_ptr<hal::AudioSource> microphone;  // null: the board has none (buttons only)
  std::unique_ptr<hal::AudioSink> speaker;       // null: the guide explains silently
  // What only this board can check or keep (the sim: ground truth, recordings). Never null.
  std::unique_ptr<BoardChecks> checks = std::make_unique<BoardChecks>();
  std::optional<double> scripted_duration_s;  // a scripted board's visit length
};

// The clock and the service notifier (cheap, first).
void open_clock_and_notifier(Board& board, const BoardOptions& options);
// The display; its GL context is current on the calling thread afterwards.
Status open_display(Board& board);
// Input lines, lamps, depth sensor, microphone and speaker.
Status open_devices(Board& board, const BoardOptions& options);

}  // namespace kiosk::firmware
