// appliance-on-fake-gpio: guide-appliance (firmware/main.cpp, its main renamed at compile time)
// in a process that also holds an emulated gpiochip (FakeGpioChip: umockdev; its event fds are
// pipes of this process, so the chip and the appliance must share it). Before the appliance
// starts, a thread waits for the board to request its input lines and then writes the
// scenario's presses and presence levels (chatter included, as hal/sim makes them) into the
// line event fds, stamped on the board clock; the appliance reads them through the real
// libgpiod like any board. At exit it prints what the lamps' lines were driven to.
//
//   appliance-on-fake-gpio <guide-appliance arguments>   (needs --scenario; run under the preload)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "fake_gpiochip.hpp"
#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_input_lines.hpp"

int guide_appliance_main(int argc, char** argv);

namespace {

// The chip of tests/integration/gpio/gpio_board.toml: offsets 0-5 the inputs (in the board's
// order), 8-13 the lamps.
const std::vector<std::string> kInputs = {"up", "down", "select", "back", "talk", "presence"};
const std::vector<std::string> kChipLines = {"BTN_UP",   "BTN_DOWN",   "BTN_SELECT", "BTN_BACK",   "BTN_TALK",
                                             "PIR",      "",           "",           "LED_LISTEN", "LED_UP",
                                             "LED_DOWN", "LED_SELECT", "LED_BACK",   "LED_TALK"};
const bool kActiveLow[] = {true, true, true, true, true, false};  // buttons pull low, the PIR drives high

std::string scenario_of(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--scenario") == 0) return argv[i + 1];
  return "";
}

void press_buttons(kiosk::test::FakeGpioChip& chip, std::vector<kiosk::hal::LineEvent> edges) {
  for (int i = 0; i < 5000; ++i) {  // the board opens its lines during boot
    bool all = true;
    for (std::uint32_t k = 0; k < kInputs.size(); ++k) all = all && chip.request_of(k).requested;
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (const kiosk::hal::LineEvent& e : edges)
    chip.inject_edge(e.line, e.active != kActiveLow[e.line], static_cast<std::uint64_t>(e.timestamp_ns));
}

}  // namespace

int main(int argc, char** argv) {
  if (!kiosk::test::FakeGpioChip::available()) {
    std::fprintf(stderr, "appliance-on-fake-gpio: run with LD_PRELOAD=libumockdev-preload.so.0\n");
    return 2;
  }
  auto scenario = kiosk::hal::sim::load_scenario(scenario_of(argc, argv));
  if (!scenario) {
    std::fprintf(stderr, "appliance-on-fake-gpio: %s\n", scenario.error().message.c_str());
    return 2;
  }
  // The same raw edges the sim board would give (SimInputLines), for the same board lines.
  auto sim = kiosk::hal::sim::SimInputLines::create(*scenario, kInputs);
  if (!sim) {
    std::fprintf(stderr, "appliance-on-fake-gpio: %s\n", sim.error().message.c_str());
    return 2;
  }
  const std::vector<kiosk::hal::LineEvent> edges((*sim)->edges().begin(), (*sim)->edges().end());
  kiosk::test::FakeGpioChip chip("gpiochip0", "kiosk-buttons", kChipLines);
  std::thread presser(press_buttons, std::ref(chip), edges);
  const int rc = guide_appliance_main(argc, argv);
  presser.join();
  std::printf("fake-gpio: %zu edges injected\n", edges.size());
  for (std::uint32_t k = 8; k < kChipLines.size(); ++k)
    std::printf("fake-gpio: %s writes=%d level=%d\n", kChipLines[k].c_str(), chip.value_writes(k),
                chip.physical_value(k));
  return rc;
}
