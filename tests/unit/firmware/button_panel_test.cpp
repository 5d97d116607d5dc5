// The button panel counts a press however late the tick that reads it: a whole press (down,
// chatter, up again) handed over in one read, as after an overrun, is still one press.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "firmware/guide/button_panel.hpp"

namespace kiosk::firmware {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Lines that hand out scripted edges up to the time they are polled at.
class ScriptedLines final : public hal::InputLines {
 public:
  explicit ScriptedLines(std::vector<hal::LineEvent> edges) : edges_(std::move(edges)) {}
  std::span<const std::string> names() const override { return names_; }
  Result<std::size_t> poll(std::int64_t now_ns, std::span<hal::LineEvent> out) override {
    std::size_t n = 0;
    while (n < out.size() && next_ < edges_.size() && edges_[next_].timestamp_ns <= now_ns) out[n++] = edges_[next_++];
    return n;
  }

 private:
  std::vector<std::string> names_{"down", "select", "presence"};
  std::vector<hal::LineEvent> edges_;
  std::size_t next_ = 0;
};

BoardConfig three_lines() {
  BoardConfig b;
  b.lines = {{"down", 20, {}}, {"select", 20, {}}, {"presence", 200, {}}};
  return b;
}

ButtonPanel panel(const BoardConfig& b) {
  LineRoles r;
  r.down = 0, r.select = 1, r.presence = 2;
  r.destination_of_line = {-1, -1, -1};
  return ButtonPanel(b, r);
}

// Down pressed at 1000 ms with two bounces 1.5 ms apart, released 120 ms later (bounces too).
std::vector<hal::LineEvent> one_press_of_down(std::int64_t at_ns) {
  std::vector<hal::LineEvent> e;
  for (std::int64_t edge : {at_ns, at_ns + 120 * kMs})
    for (int k = 0; k < 5; ++k) e.push_back({edge + k * 3 * kMs / 2, 0, (edge == at_ns) == (k % 2 == 0)});
  return e;
}

TEST(ButtonPanel, ReadsAPressOnTheTickAfterIt) {
  const BoardConfig b = three_lines();
  ButtonPanel p = panel(b);
  ScriptedLines lines(one_press_of_down(1000 * kMs));
  int downs = 0;
  for (std::int64_t t = 0; t <= 2000 * kMs; t += 33 * kMs) {
    StateInputs in;
    p.read(lines, t, in);
    downs += in.down;
  }
  EXPECT_EQ(downs, 1);
}

TEST(ButtonPanel, APressAndItsReleaseInOneLateReadIsStillAPress) {
  const BoardConfig b = three_lines();
  ButtonPanel p = panel(b);
  ScriptedLines lines(one_press_of_down(1000 * kMs));
  StateInputs before;
  p.read(lines, 900 * kMs, before);
  EXPECT_FALSE(before.down);
  StateInputs late;  // the next tick 400 ms later: the press is over
  p.read(lines, 1300 * kMs, late);
  EXPECT_TRUE(late.down);
  StateInputs after;
  p.read(lines, 1333 * kMs, after);
  EXPECT_FALSE(after.down) << "counted once";
}

TEST(ButtonPanel, ChatterShorterThanTheDebounceTimeIsNoPress) {
  const BoardConfig b = three_lines();
  ButtonPanel p = panel(b);
  // Down touched for 5 ms only, all of it read in one late tick.
  ScriptedLines lines({{1000 * kMs, 0, true}, {1005 * kMs, 0, false}});
  StateInputs in;
  p.read(lines, 1500 * kMs, in);
  EXPECT_FALSE(in.down);
}

TEST(ButtonPanel, PresenceLevelSurvivesALateRead) {
  const BoardConfig b = three_lines();
  ButtonPanel p = panel(b);
  ScriptedLines lines({{1000 * kMs, 2, true}});
  StateInputs in;
  p.read(lines, 1100 * kMs, in);
  EXPECT_FALSE(p.presence()) << "not yet 200 ms";
  p.read(lines, 1300 * kMs, in);
  EXPECT_TRUE(p.presence());
}

}  // namespace
}  // namespace kiosk::firmware
