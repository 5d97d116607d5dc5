// READY=1 follows the first frame the display says is on screen, once, whatever the backend.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "firmware/loop/ready_gate.hpp"

namespace kiosk::firmware {
namespace {

// A display whose frames reach the screen only when the test says so (a KMS flip that has
// not completed, a projector unplugged at boot).
class HeldBackDisplay final : public hal::Display {
 public:
  hal::DisplaySize size() const override { return {4, 4}; }
  std::uint32_t framebuffer() const override { return 0; }
  Status begin_frame() override { return {}; }
  Status present() override {
    ++stats.frames_presented;
    return {};
  }
  Status read_pixels(std::span<std::uint8_t>) override { return make_error("none"); }
  std::string describe() const override { return "held back"; }
  hal::DisplayStats presentation_stats() const override { return stats; }
  void show(std::int64_t at_ns) {
    ++stats.frames_shown;
    stats.first_shown_ns = at_ns;
    stats.on_screen = true;
  }
  hal::DisplayStats stats;
};

class RecordingNotifier final : public hal::ServiceNotifier {
 public:
  void ready(std::string_view status) override { said.push_back("READY=1 " + std::string(status)); }
  void status(std::string_view status) override { said.push_back("STATUS=" + std::string(status)); }
  void watchdog() override { said.push_back("WATCHDOG=1"); }
  void stopping() override { said.push_back("STOPPING=1"); }
  std::int64_t watchdog_interval_us() const override { return 0; }
  std::vector<std::string> said;
};

TEST(ReadyGate, WaitsForAFrameOnScreenNotAPresentedOne) {
  HeldBackDisplay display;
  RecordingNotifier notifier;
  ReadyGate gate;
  for (int tick = 0; tick < 5; ++tick) {
    ASSERT_TRUE(display.present());
    EXPECT_FALSE(gate.poll(display, notifier, "on the wall"));
  }
  EXPECT_TRUE(notifier.said.empty());
  EXPECT_FALSE(gate.ready());
  display.show(42);
  EXPECT_TRUE(gate.poll(display, notifier, "on the wall"));
  ASSERT_EQ(notifier.said.size(), 1u);
  EXPECT_EQ(notifier.said[0], "READY=1 on the wall");
}

TEST(ReadyGate, SaysReadyOnlyOnce) {
  HeldBackDisplay display;
  RecordingNotifier notifier;
  ReadyGate gate;
  display.show(0);  // CLOCK_MONOTONIC 0 is a time, not "never"
  for (int tick = 0; tick < 3; ++tick) EXPECT_TRUE(gate.poll(display, notifier, "x"));
  display.stats.on_screen = false;  // an outage later does not take READY back
  EXPECT_TRUE(gate.poll(display, notifier, "x"));
  EXPECT_EQ(notifier.said.size(), 1u);
  EXPECT_TRUE(gate.ready());
}

}  // namespace
}  // namespace kiosk::firmware
