// Which backend serves each interface, by the board config's backend names. Each backend's
// opening lives in its own board_<backend>.cpp; this file only dispatches.
#include "firmware/board/board.hpp"
#include "firmware/board/board_alsa.hpp"
#include "firmware/board/board_gpio.hpp"
#include "firmware/board/board_kms.hpp"
#include "firmware/board/board_kinect2.hpp"
#include "firmware/board/board_sim.hpp"
#include "firmware/board/board_v4l2.hpp"
#include "hal/clock/monotonic_clock.hpp"
#include "hal/clock/sim_clock.hpp"
#include "hal/display_offscreen/offscreen_display.hpp"
#include "hal/systemd_notify/systemd_notifier.hpp"

namespace kiosk::firmware {

void open_clock_and_notifier(Board& board, const BoardOptions& options) {
  if (options.simulated_clock) board.clock = std::make_unique<hal::SimClock>();
  else board.clock = std::make_unique<hal::MonotonicClock>();
  board.notifier = std::make_unique<hal::SystemdNotifier>();
}

Status open_display(Board& board) {
  const BoardConfig& c = board.config;
  if (c.display_backend == "kms") return open_kms_display(board);
  auto display = hal::open_offscreen_display({c.display_width_px, c.display_height_px, hal::EglPlatform::kSurfaceless});
  if (!display) return display.error();
  board.display = std::move(*display);
  return {};
}

Status open_devices(Board& board, const BoardOptions& options) {
  const BoardConfig& c = board.config;
  if (board_uses_sim(c))
    if (Status s = open_sim_devices(board, options.scenario); !s) return s;
  if (c.input_backend == "gpio")
    if (Status s = open_gpio_inputs(board, board.clock->now_ns()); !s) return s;
  if (c.output_backend == "gpio")
    if (Status s = open_gpio_outputs(board); !s) return s;
  if (c.output_backend == "sim") open_sim_outputs(board);
  if (c.depth_backend == "v4l2")
    if (Status s = open_v4l2_depth(board); !s) return s;
  if (c.depth_backend == "kinect2")
    if (Status s = open_kinect2_depth(board); !s) return s;
  return open_alsa_audio(board);
}

}  // namespace kiosk::firmware
