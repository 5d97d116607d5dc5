// The calibration session over synthetic button edges: presses and holds move the crosshair by
// the documented steps, select and back walk the marks, four degenerate marks are refused with
// the reason and can be corrected, the check pattern's select asks for a save and back leaves.
#include <gtest/gtest.h>

#include "firmware/calibration/calibration_session.hpp"

namespace kiosk::firmware {
namespace {

using Phase = CalibrationSession::Phase;
constexpr std::int64_t kMs = 1'000'000;

CalibrationSetup setup(std::string prompt = "") {
  CalibrationSetup s;
  s.width_px = 960, s.height_px = 540;
  const char* names[4] = {"A lower-left", "B lower-right", "C upper-right", "D upper-left"};
  const Eigen::Vector2d board[4] = {{0.02, 0.02}, {1.18, 0.02}, {1.18, 0.88}, {0.02, 0.88}};
  const Eigen::Vector2d start[4] = {{324, 292}, {636, 292}, {636, 60}, {324, 60}};
  for (int i = 0; i < 4; ++i) s.marks[i] = {names[i], board[i], start[i]};
  s.prompt = std::move(prompt);
  return s;
}

// Presses `button` at t_ms for hold_ms.
void press(CalibrationSession& s, CalibrationButton button, double t_ms, double hold_ms = 100) {
  s.on_edge({button, true, static_cast<std::int64_t>(t_ms * kMs)});
  s.on_edge({button, false, static_cast<std::int64_t>((t_ms + hold_ms) * kMs)});
}

TEST(CalibrationSession, HeldStepsAreOnePixelThenTwentyThenTwoHundredPerSecond) {
  EXPECT_EQ(held_steps_px(0), 1);
  EXPECT_EQ(held_steps_px(399 * kMs), 1);
  EXPECT_EQ(held_steps_px(450 * kMs), 2);
  EXPECT_EQ(held_steps_px(1400 * kMs), 21);
  EXPECT_EQ(held_steps_px(1405 * kMs), 22);
  EXPECT_EQ(held_steps_px(2400 * kMs), 221);
  for (std::int64_t t = 0; t < 5000; t += 7) EXPECT_LE(held_steps_px(t * kMs), held_steps_px((t + 7) * kMs));
}

TEST(CalibrationSession, PressesMoveTheCrosshairAcrossThenUpAndDown) {
  CalibrationSession s(setup());
  EXPECT_EQ(s.phase(), Phase::kMarking);
  press(s, CalibrationButton::kUp, 0);          // +1 right
  press(s, CalibrationButton::kUp, 200, 1900);  // held 1.9 s: 21 + 100 right
  press(s, CalibrationButton::kDown, 2300);     // 1 left
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(324 + 1 + 121 - 1, 292));
  press(s, CalibrationButton::kSelect, 2500);
  EXPECT_FALSE(s.horizontal());
  press(s, CalibrationButton::kUp, 2700, 600);  // up on the wall: 5 px towards y = 0
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(445, 287));
  press(s, CalibrationButton::kSelect, 3500);
  EXPECT_EQ(s.mark(), 1);
  ASSERT_EQ(s.placed().size(), 1u);
  EXPECT_EQ(s.placed()[0], Eigen::Vector2d(445, 287));
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(636, 292));  // the next mark's start
}

TEST(CalibrationSession, AHeldButtonShowsItsStepsBeforeItIsReleased) {
  CalibrationSession s(setup());
  s.on_edge({CalibrationButton::kDown, true, 0});
  s.advance(1400 * kMs);
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(324 - 21, 292));
  s.on_edge({CalibrationButton::kUp, true, 1500 * kMs});  // the other button is ignored meanwhile
  s.on_edge({CalibrationButton::kDown, false, 3000 * kMs});
  EXPECT_EQ(s.crosshair_px().x(), 0);                      // 321 px left, stopped at the image's edge
  s.on_edge({CalibrationButton::kUp, false, 3100 * kMs});  // a release without its press: nothing
  EXPECT_EQ(s.crosshair_px().x(), 0);
}

TEST(CalibrationSession, BackGoesToThePreviousAxisAndMarkThenLeaves) {
  CalibrationSession s(setup());
  press(s, CalibrationButton::kSelect, 0);
  press(s, CalibrationButton::kUp, 200);
  press(s, CalibrationButton::kSelect, 400);  // A placed at (324, 291)
  EXPECT_EQ(s.mark(), 1);
  press(s, CalibrationButton::kBack, 600);
  EXPECT_EQ(s.mark(), 0);
  EXPECT_FALSE(s.horizontal());
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(324, 291));  // where it was put
  press(s, CalibrationButton::kBack, 800);
  EXPECT_TRUE(s.horizontal());
  EXPECT_EQ(s.phase(), Phase::kMarking);
  press(s, CalibrationButton::kBack, 1000);
  EXPECT_EQ(s.phase(), Phase::kLeft);
}

TEST(CalibrationSession, DegenerateMarksAreRefusedWithTheReasonAndCanBeCorrected) {
  CalibrationSession s(setup());
  double t = 0;
  auto next = [&] { press(s, CalibrationButton::kSelect, t += 200); };
  next(), next();  // A at its start
  next(), next();  // B at its start
  // C 100 px right, then down onto the line through A and B (its start is 232 px above them).
  press(s, CalibrationButton::kUp, t += 200, 1400 + (100 - 21 + 0.5) * 5);
  t += 2000;
  next();
  press(s, CalibrationButton::kDown, t += 200, 1400 + (232 - 21 + 0.5) * 5);
  t += 3000;
  next();
  next(), next();  // D
  EXPECT_EQ(s.phase(), Phase::kMarking);
  EXPECT_NE(s.error().find("marks A lower-left, B lower-right and C upper-right lie on one line"), std::string::npos)
      << s.error();
  EXPECT_FALSE(s.candidate());
  press(s, CalibrationButton::kBack, t += 200);  // D's across
  press(s, CalibrationButton::kBack, t += 200);  // C's up and down
  EXPECT_TRUE(s.error().empty());
  press(s, CalibrationButton::kUp, t += 200, 1400 + (232 - 21 + 0.5) * 5);
  t += 3000;
  next();
  next(), next();
  ASSERT_EQ(s.phase(), Phase::kCheck) << s.error();
  ASSERT_TRUE(s.candidate());
  EXPECT_EQ(s.placed().size(), 4u);
  EXPECT_EQ(s.placed()[2], Eigen::Vector2d(736, 60));
  press(s, CalibrationButton::kSelect, t += 200);
  EXPECT_EQ(s.phase(), Phase::kSaveWanted);
  s.save_failed("/data/calibration.toml: No space left on device");
  EXPECT_EQ(s.phase(), Phase::kCheck);
  EXPECT_EQ(s.error(), "not saved: /data/calibration.toml: No space left on device");
  const CalibrationRecord r = s.record();
  EXPECT_EQ(r.marks[3].name, "D upper-left");
  EXPECT_EQ(r.marks[3].px, Eigen::Vector2d(324, 60));
  EXPECT_EQ(r.image_width_px, 960);
  press(s, CalibrationButton::kBack, t += 200);
  EXPECT_EQ(s.phase(), Phase::kLeft);  // back at the check pattern: leave without saving
}

TEST(CalibrationSession, APromptComesFirstWhenGiven) {
  CalibrationSession s(setup("the content's board is 1.5 x 1.0 m"));
  EXPECT_EQ(s.phase(), Phase::kPrompt);
  press(s, CalibrationButton::kUp, 0);  // moves nothing
  press(s, CalibrationButton::kSelect, 200);
  EXPECT_EQ(s.phase(), Phase::kMarking);
  EXPECT_EQ(s.crosshair_px(), Eigen::Vector2d(324, 292));
  CalibrationSession left(setup("prompt"));
  press(left, CalibrationButton::kBack, 0);
  EXPECT_EQ(left.phase(), Phase::kLeft);
}

}  // namespace
}  // namespace kiosk::firmware
