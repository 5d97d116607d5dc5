// hal/gpio through the real libgpiod 1.6 against FakeGpioChip (umockdev): lines found by offset
// and by name, request flags as the kernel sees them, both edges with the kernel's timestamps,
// chatter cleaned by runtime/input's debouncer, active-low, a busy line, a missing chip, a chip
// vanishing and coming back, output lines.
#include <linux/gpio.h>

#include <gtest/gtest.h>

#include <array>

#include "fake_gpiochip.hpp"
#include "hal/gpio/gpio_input_lines.hpp"
#include "hal/gpio/gpio_output_lines.hpp"
#include "input/debouncer.hpp"

namespace kiosk::hal::gpio {
namespace {

using test::FakeGpioChip;
constexpr std::int64_t kMs = 1'000'000;

class GpioLines : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!FakeGpioChip::available()) GTEST_SKIP() << "needs LD_PRELOAD=libumockdev-preload.so.0 (umockdev-wrapper)";
    chip_ = std::make_unique<FakeGpioChip>(
        "gpiochip3", "fake-kiosk-gpio",
        std::vector<std::string>{"", "BTN_UP", "BTN_DOWN", "BTN_SELECT", "PIR", "LED_SELECT", "LED_LISTEN", ""});
  }
  static GpioChipConfig buttons(std::string chip) {
    GpioChipConfig c;
    c.chip = std::move(chip);
    c.lines = {{"up", std::nullopt, "BTN_UP", true, Bias::pull_up},
               {"select", 3u, "", true, Bias::pull_up},
               {"presence", std::nullopt, "PIR", false, Bias::pull_down}};
    return c;
  }
  std::size_t poll_all(GpioInputLines& lines, std::int64_t now_ns) {
    auto n = lines.poll(now_ns, edges_);
    EXPECT_TRUE(n.ok());
    return n ? *n : 0;
  }
  std::unique_ptr<FakeGpioChip> chip_;
  std::array<LineEvent, 64> edges_{};
};

TEST_F(GpioLines, RequestsBothEdgesWithActiveLowAndBiasByOffsetAndByName) {
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  const auto up = chip_->request_of(1);
  EXPECT_TRUE(up.requested);
  EXPECT_EQ(up.consumer, "guide-kiosk");
  EXPECT_EQ(up.handle_flags,
            GPIOHANDLE_REQUEST_INPUT | GPIOHANDLE_REQUEST_ACTIVE_LOW | GPIOHANDLE_REQUEST_BIAS_PULL_UP);
  EXPECT_EQ(up.event_flags, GPIOEVENT_REQUEST_BOTH_EDGES);
  EXPECT_TRUE(chip_->request_of(3).requested);
  EXPECT_EQ(chip_->request_of(4).handle_flags, GPIOHANDLE_REQUEST_INPUT | GPIOHANDLE_REQUEST_BIAS_PULL_DOWN);
  EXPECT_FALSE(chip_->request_of(2).requested);
  ASSERT_EQ((*lines)->names().size(), 3u);
  EXPECT_EQ((*lines)->names()[1], "select");
}

TEST_F(GpioLines, OpensTheChipByItsLabelAndByItsDevName) {
  EXPECT_TRUE(GpioInputLines::open(buttons("fake-kiosk-gpio"), 0).ok());
  EXPECT_TRUE(GpioInputLines::open(buttons("gpiochip3"), 0).ok());
}

TEST_F(GpioLines, EdgesCarryTheKernelTimestampAndActiveLowMeansPressed) {
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  EXPECT_EQ(poll_all(**lines, 0), 0u);
  ASSERT_TRUE(chip_->inject_edge(3, false, 5'000 * kMs));  // select: pulled low = pressed
  ASSERT_TRUE(chip_->inject_edge(3, true, 5'040 * kMs));
  ASSERT_TRUE(chip_->inject_edge(4, true, 5'010 * kMs));  // presence: high = someone there
  ASSERT_EQ(poll_all(**lines, 6'000 * kMs), 3u);
  EXPECT_EQ(edges_[0].timestamp_ns, 5'000 * kMs);
  EXPECT_EQ(edges_[0].line, 1);
  EXPECT_TRUE(edges_[0].active);
  EXPECT_EQ(edges_[1].timestamp_ns, 5'010 * kMs);  // merged in time order across lines
  EXPECT_EQ(edges_[1].line, 2);
  EXPECT_TRUE(edges_[1].active);
  EXPECT_EQ(edges_[2].timestamp_ns, 5'040 * kMs);
  EXPECT_FALSE(edges_[2].active);
  EXPECT_EQ(poll_all(**lines, 7'000 * kMs), 0u);
}

TEST_F(GpioLines, EdgesAreHandedOutUpToNowAndWhatDoesNotFitWaits) {
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  for (int k = 0; k < 6; ++k) chip_->inject_edge(4, k % 2 == 0, static_cast<std::uint64_t>(100 + k * 10) * kMs);
  EXPECT_EQ(poll_all(**lines, 125 * kMs), 3u) << "edges at 100, 110, 120 ms";
  std::array<LineEvent, 2> two{};
  auto n = (*lines)->poll(500 * kMs, two);
  ASSERT_TRUE(n.ok());
  ASSERT_EQ(*n, 2u);
  EXPECT_EQ(two[0].timestamp_ns, 130 * kMs);
  EXPECT_EQ(two[1].timestamp_ns, 140 * kMs);
  ASSERT_EQ(poll_all(**lines, 500 * kMs), 1u);
  EXPECT_EQ(edges_[0].timestamp_ns, 150 * kMs);
  EXPECT_FALSE(edges_[0].active);
}

TEST_F(GpioLines, ChatterThroughTheDebouncerGivesOnePress) {
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  const std::array<std::int64_t, 3> debounce{20 * kMs, 20 * kMs, 200 * kMs};
  input::Debouncer debouncer(debounce);
  // A press at 1 s bouncing 4 times 1.5 ms apart, held 120 ms, bouncing again on release;
  // each physical edge reaches the chip when its time has come, as on the board.
  struct Edge {
    std::int64_t at_ns;
    bool high;
  };
  std::vector<Edge> physical;
  for (int k = 0; k < 9; ++k) physical.push_back({1'000 * kMs + k * 1'500'000, k % 2 == 1});
  for (int k = 0; k < 9; ++k) physical.push_back({1'120 * kMs + k * 1'500'000, k % 2 == 0});
  std::vector<LineEvent> clean;
  std::array<LineEvent, 8> out{};
  std::size_t next = 0;
  for (std::int64_t now = 990 * kMs; now < 1'400 * kMs; now += 2 * kMs) {
    for (; next < physical.size() && physical[next].at_ns <= now; ++next)
      chip_->inject_edge(1, physical[next].high, static_cast<std::uint64_t>(physical[next].at_ns));
    const std::size_t raw = poll_all(**lines, now);
    for (std::size_t i = 0; i < raw; ++i) debouncer.push(edges_[i]);
    const std::size_t n = debouncer.poll(now, out);
    clean.insert(clean.end(), out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
  }
  ASSERT_EQ(clean.size(), 2u);
  EXPECT_TRUE(clean[0].active);
  EXPECT_EQ(clean[0].line, 0);
  EXPECT_FALSE(clean[1].active);
  EXPECT_EQ(clean[0].timestamp_ns, 1'012 * kMs) << "the press is the burst's last edge, stamped by the kernel";
  EXPECT_EQ(clean[1].timestamp_ns, 1'132 * kMs);
}

TEST_F(GpioLines, ABusyLineIsRefusedNamingKeyChipAndConsumer) {
  chip_->hold_line(3, "gpio-keys");
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_FALSE(lines.ok());
  const std::string& m = lines.error().message;
  EXPECT_NE(m.find("input.line \"select\""), std::string::npos) << m;
  EXPECT_NE(m.find("gpiochip3 [fake-kiosk-gpio]"), std::string::npos) << m;
  EXPECT_NE(m.find("in use by \"gpio-keys\""), std::string::npos) << m;
  EXPECT_FALSE(chip_->request_of(1).requested) << "the lines requested before are released";
}

TEST_F(GpioLines, AMissingChipOrLineIsRefusedNamingTheKey) {
  auto by_path = GpioInputLines::open(buttons("/dev/gpiochip9"), 0);
  ASSERT_FALSE(by_path.ok());
  EXPECT_NE(by_path.error().message.find("input.chip: no GPIO chip \"/dev/gpiochip9\""), std::string::npos)
      << by_path.error().message;
  EXPECT_NE(by_path.error().message.find("present: gpiochip3 [fake-kiosk-gpio])"), std::string::npos)
      << by_path.error().message;
  auto by_label = GpioInputLines::open(buttons("pinctrl-bcm2711"), 0);
  ASSERT_FALSE(by_label.ok());
  EXPECT_NE(by_label.error().message.find("\"pinctrl-bcm2711\""), std::string::npos) << by_label.error().message;
  GpioChipConfig c = buttons("/dev/gpiochip3");
  c.lines[0].name = "BTN_TALK";
  auto no_line = GpioInputLines::open(c, 0);
  ASSERT_FALSE(no_line.ok());
  EXPECT_NE(no_line.error().message.find("input.line \"up\": no line \"BTN_TALK\" on gpiochip3"), std::string::npos)
      << no_line.error().message;
  c = buttons("/dev/gpiochip3");
  c.lines[1].offset = 8;
  auto past_end = GpioInputLines::open(c, 0);
  ASSERT_FALSE(past_end.ok());
  EXPECT_NE(past_end.error().message.find("no line 8 on gpiochip3 [fake-kiosk-gpio] (the chip has 8 lines)"),
            std::string::npos)
      << past_end.error().message;
}

TEST_F(GpioLines, AVanishedChipReleasesHeldLinesAndIsReopened) {
  GpioChipConfig c = buttons("/dev/gpiochip3");
  c.retry_interval_ns = 500 * kMs;
  auto lines = GpioInputLines::open(c, 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  chip_->inject_edge(1, false, 100 * kMs);  // up pressed
  ASSERT_EQ(poll_all(**lines, 200 * kMs), 1u);
  chip_->vanish();
  ASSERT_EQ(poll_all(**lines, 300 * kMs), 1u);
  EXPECT_EQ(edges_[0].line, 0);
  EXPECT_FALSE(edges_[0].active) << "a held button is let go when its chip goes";
  EXPECT_EQ(edges_[0].timestamp_ns, 300 * kMs);
  EXPECT_FALSE((*lines)->link().connected);
  EXPECT_EQ((*lines)->link().losses, 1u);
  EXPECT_NE((*lines)->link().last_error.find("lost"), std::string::npos);
  EXPECT_EQ(poll_all(**lines, 900 * kMs), 0u);  // retried, still gone
  EXPECT_NE((*lines)->link().last_error.find("no GPIO chip"), std::string::npos) << (*lines)->link().last_error;
  chip_->reappear();
  EXPECT_EQ(poll_all(**lines, 1'000 * kMs), 0u);  // before the next retry
  EXPECT_FALSE((*lines)->link().connected);
  EXPECT_EQ(poll_all(**lines, 1'500 * kMs), 0u);
  EXPECT_TRUE((*lines)->link().connected);
  EXPECT_EQ((*lines)->link().reconnects, 1u);
  chip_->inject_edge(3, false, 1'600 * kMs);
  ASSERT_EQ(poll_all(**lines, 1'700 * kMs), 1u);
  EXPECT_EQ(edges_[0].line, 1);
}

TEST_F(GpioLines, OutputsAreDrivenWithActiveLowAndOnlyOnChange) {
  GpioChipConfig c;
  c.config_key = "output";
  c.chip = "fake-kiosk-gpio";
  c.lines = {{"backlight:select", std::nullopt, "LED_SELECT", false, Bias::as_is},
             {"listening", 6u, "", true, Bias::as_is}};
  auto out = GpioOutputLines::open(c);
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_TRUE(chip_->request_of(5).is_output);
  EXPECT_EQ(chip_->physical_value(5), 0);
  EXPECT_EQ(chip_->physical_value(6), 1) << "active-low and off: high";
  ASSERT_TRUE((*out)->set(1, true, 0).ok());
  EXPECT_EQ(chip_->physical_value(6), 0);
  const int writes = chip_->value_writes(6);
  ASSERT_TRUE((*out)->set(1, true, 0).ok());
  EXPECT_EQ(chip_->value_writes(6), writes);
  ASSERT_TRUE((*out)->set(0, true, 0).ok());
  EXPECT_EQ(chip_->physical_value(5), 1);
  EXPECT_TRUE((*out)->level(0));
}

TEST_F(GpioLines, OutputsOfAVanishedChipAreReportedOnceAndRestoredWhenItIsBack) {
  GpioChipConfig c;
  c.config_key = "output";
  c.chip = "/dev/gpiochip3";
  c.retry_interval_ns = 500 * kMs;
  c.lines = {{"backlight:select", 5u, "", false, Bias::as_is}, {"listening", 6u, "", false, Bias::as_is}};
  auto out = GpioOutputLines::open(c);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_TRUE((*out)->set(0, true, 0).ok());
  chip_->vanish();
  Status lost = (*out)->set(1, true, 100 * kMs);
  ASSERT_FALSE(lost.ok());
  EXPECT_NE(lost.error().message.find("output.chip /dev/gpiochip3: lost"), std::string::npos) << lost.error().message;
  EXPECT_TRUE((*out)->set(1, true, 200 * kMs).ok()) << "reported once";
  EXPECT_FALSE((*out)->link().connected);
  chip_->reappear();
  EXPECT_TRUE((*out)->set(1, true, 700 * kMs).ok());
  EXPECT_TRUE((*out)->link().connected);
  EXPECT_EQ((*out)->link().reconnects, 1u);
  EXPECT_EQ(chip_->physical_value(5), 1) << "the levels asked for are back";
  EXPECT_EQ(chip_->physical_value(6), 1);
}

TEST_F(GpioLines, LevelsAtOpenThatCannotBeReadAreCounted) {
  // The fake's event fds are pipes, which do not answer GPIOHANDLE_GET_LINE_VALUES_IOCTL.
  auto lines = GpioInputLines::open(buttons("/dev/gpiochip3"), 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  EXPECT_EQ((*lines)->link().levels_unknown_at_open, 3u);
}

}  // namespace
}  // namespace kiosk::hal::gpio
