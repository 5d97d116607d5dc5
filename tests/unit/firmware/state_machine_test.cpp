#include "firmware/guide/guide_state_machine.hpp"

#include <gtest/gtest.h>

namespace kiosk::firmware {
namespace {

constexpr int kDestinations = 5;

struct Driver {
  GuideStateMachine m{StateTimings{3.0, 30.0, 8.0, 3.0, 20.0}, kDestinations};
  double now = 0;
  StateInputs in;
  StateActions last;

  // Steps at 30 fps for `seconds` with the current inputs (presses last one tick only).
  void run(double seconds) {
    for (double end = now + seconds; now < end; now += 1.0 / 30) step();
  }
  void step() {
    in.now_s = now;
    last = m.step(in);
    in.up = in.down = in.select = in.back = false;
    in.heard_destination = in.destination_button = -1;
    in.explanation_done = false;
  }
};

TEST(GuideStateMachine, AWholeVisitByButtons) {
  Driver d;
  d.run(1.0);
  EXPECT_EQ(d.m.state(), GuideState::kAttract);
  d.in.present = true;
  d.step();
  EXPECT_EQ(d.m.state(), GuideState::kGreet);
  EXPECT_EQ(d.last.motion_state, "greet");
  d.run(3.1);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  d.in.down = true, d.step();
  d.in.down = true, d.step();
  EXPECT_EQ(d.m.highlighted(), 2);
  d.in.select = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 2);
  d.run(10);
  d.in.explanation_done = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kFarewell);
  d.run(3.1);
  EXPECT_EQ(d.m.state(), GuideState::kAttract);
  d.run(2);
  EXPECT_EQ(d.m.state(), GuideState::kAttract) << "the same visitor is not greeted twice";
  d.in.present = false, d.step();
  d.in.present = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kGreet) << "a new visitor is";
  d.run(3.1);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.m.highlighted(), 0) << "and starts at the top of the list";
}

TEST(GuideStateMachine, TheVisitorLeavingMidExplanationStopsTheRoute) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.in.select = true, d.step();
  ASSERT_EQ(d.m.state(), GuideState::kExplain);
  d.in.present = false, d.step();
  EXPECT_TRUE(d.last.stop_route);
  EXPECT_EQ(d.m.state(), GuideState::kFarewell);
}

TEST(GuideStateMachine, ANewChoiceDuringAnExplanationReopensTheList) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.in.select = true, d.step();
  ASSERT_EQ(d.m.state(), GuideState::kExplain);
  d.in.down = true, d.step();
  EXPECT_TRUE(d.last.stop_route);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.m.highlighted(), 1);
}

TEST(GuideStateMachine, NobodyChoosingEndsInAFarewell) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  ASSERT_EQ(d.m.state(), GuideState::kSelect);
  d.run(29);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  d.run(1.1);
  EXPECT_EQ(d.m.state(), GuideState::kFarewell);
}

TEST(GuideStateMachine, AHeardDestinationIsConfirmedBeforeTheExplanation) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.in.heard_destination = 4, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kConfirm);
  EXPECT_EQ(d.m.confirming(), 4);
  EXPECT_EQ(d.last.start_route_to, -1);
  d.run(1);
  d.in.select = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 4);
}

TEST(GuideStateMachine, AnUnconfirmedRequestGoesBackToTheList) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.in.heard_destination = 1, d.step();
  d.in.back = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.m.confirming(), -1);
  d.in.heard_destination = 3, d.step();
  d.run(8.1);
  EXPECT_EQ(d.m.state(), GuideState::kSelect) << "confirm_timeout_s without an answer";
}

TEST(GuideStateMachine, ADestinationButtonExplainsAtOnceEvenFromAttract) {
  Driver d;
  d.in.destination_button = 3, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 3);
}

TEST(GuideStateMachine, APasserByGetsAWelcomingGestureNowAndThen) {
  Driver d;
  d.in.passer_by = true, d.step();
  EXPECT_EQ(d.last.motion_state, "greet");
  EXPECT_EQ(d.m.state(), GuideState::kAttract);
  int gestures = 1;
  for (int i = 0; i < 30 * 19; ++i) d.step(), gestures += d.last.motion_state == "greet";
  EXPECT_EQ(gestures, 1) << "not again within the cooldown";
}

TEST(GuideStateMachine, TheListWrapsAround) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.in.up = true, d.step();
  EXPECT_EQ(d.m.highlighted(), kDestinations - 1);
  d.in.down = true, d.step();
  EXPECT_EQ(d.m.highlighted(), 0);
}

}  // namespace
}  // namespace kiosk::firmware
