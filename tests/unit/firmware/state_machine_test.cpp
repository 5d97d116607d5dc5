#include "firmware/guide/guide_state_machine.hpp"

#include <gtest/gtest.h>

namespace kiosk::firmware {
namespace {

constexpr int kDestinations = 5;

struct Driver {
  GuideStateMachine m{StateTimings{3.0, 30.0, 8.0, 3.0, 20.0, 0.8}, kDestinations};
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
    in.heard_candidate_count = 0;
    in.heard_answer = SpokenAnswer::none;
    in.heard_pick = -1;
    in.heard_speech_start_s = -1;
    in.explanation_done = false;
  }
  void hear(std::initializer_list<int> candidates) {
    in.heard_candidate_count = 0;
    for (int c : candidates) in.heard_candidates[in.heard_candidate_count++] = c;
    step();
  }
  void answer(SpokenAnswer a, int pick = -1) {
    in.heard_answer = a;
    in.heard_pick = pick;
    step();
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

TEST(GuideStateMachine, YesByVoiceExplainsTheConfirmedDestination) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({2});
  ASSERT_EQ(d.m.state(), GuideState::kConfirm);
  EXPECT_FALSE(d.m.choosing());
  EXPECT_TRUE(d.m.wants_answer());
  d.answer(SpokenAnswer::pick, 0);
  EXPECT_EQ(d.m.state(), GuideState::kConfirm) << "a number means nothing with one candidate";
  d.answer(SpokenAnswer::yes);
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 2);
}

TEST(GuideStateMachine, NoByVoiceGoesBackToTheListWithoutExplaining) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({2});
  d.answer(SpokenAnswer::no);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.last.start_route_to, -1);
  EXPECT_FALSE(d.m.wants_answer());
}

TEST(GuideStateMachine, SeveralCandidatesArePickedByNumberThenConfirmed) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({3, 1, 4});
  ASSERT_TRUE(d.m.choosing());
  EXPECT_EQ(d.m.candidate_count(), 3);
  EXPECT_EQ(d.m.candidate(1), 1);
  EXPECT_EQ(d.m.confirming(), -1);
  d.answer(SpokenAnswer::yes);
  EXPECT_TRUE(d.m.choosing()) << "yes to a list chooses nothing";
  d.answer(SpokenAnswer::pick, 5);
  EXPECT_TRUE(d.m.choosing()) << "no such number";
  d.answer(SpokenAnswer::pick, 1);
  EXPECT_FALSE(d.m.choosing());
  EXPECT_EQ(d.m.confirming(), 1);
  EXPECT_EQ(d.m.state(), GuideState::kConfirm) << "a spoken number is confirmed once more";
  d.answer(SpokenAnswer::yes);
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 1);
}

TEST(GuideStateMachine, ButtonsPickAmongTheCandidates) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({3, 1});
  d.in.down = true, d.step();
  EXPECT_TRUE(d.m.choosing());
  EXPECT_EQ(d.m.candidate_cursor(), 1);
  EXPECT_EQ(d.m.highlighted(), 1);
  d.in.down = true, d.step();
  EXPECT_EQ(d.m.candidate_cursor(), 0) << "wraps";
  d.in.up = true, d.step();
  d.in.select = true, d.step();
  EXPECT_EQ(d.m.state(), GuideState::kExplain) << "a press is the visitor's own choice";
  EXPECT_EQ(d.last.start_route_to, 1);
}

TEST(GuideStateMachine, NoToTheCandidatesOrTheTimeoutShowsTheListAgain) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({3, 1});
  d.answer(SpokenAnswer::no);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.m.candidate_count(), 0);
  d.hear({0, 2});
  d.run(8.1);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
  EXPECT_EQ(d.last.start_route_to, -1);
}

TEST(GuideStateMachine, ANewRequestBargesIntoAnExplanation) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({2});
  d.answer(SpokenAnswer::yes);
  ASSERT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_TRUE(d.m.wants_answer()) << "listening stays on while the guide explains";
  d.in.heard_answer = SpokenAnswer::no;  // "no, the library"
  d.hear({4});
  EXPECT_TRUE(d.last.stop_route);
  EXPECT_EQ(d.m.state(), GuideState::kConfirm);
  EXPECT_EQ(d.m.confirming(), 4);
  EXPECT_EQ(d.last.start_route_to, -1) << "the new one is confirmed first";
  d.answer(SpokenAnswer::yes);
  d.answer(SpokenAnswer::no);  // plain "no" while explaining: stop, back to the list
  EXPECT_TRUE(d.last.stop_route);
  EXPECT_EQ(d.m.state(), GuideState::kSelect);
}

TEST(GuideStateMachine, AYesBegunBeforeTheScreenChangedConfirmsNothing) {
  Driver d;
  d.in.present = true;
  d.run(3.2);
  d.hear({2});
  d.run(1.0);
  const double said_at = d.now;  // the visitor starts "yes" to destination 2 ...
  d.run(0.5);
  d.hear({4});  // ... while something else is heard and shown
  d.in.heard_speech_start_s = said_at;
  d.answer(SpokenAnswer::yes);
  EXPECT_EQ(d.m.state(), GuideState::kConfirm);
  EXPECT_EQ(d.m.confirming(), 4);
  d.run(0.5);
  d.in.heard_speech_start_s = d.now;
  d.answer(SpokenAnswer::yes);
  EXPECT_EQ(d.m.state(), GuideState::kConfirm) << "too soon to have seen it";
  d.run(0.5);
  d.in.heard_speech_start_s = d.now;
  d.answer(SpokenAnswer::yes);
  EXPECT_EQ(d.m.state(), GuideState::kExplain);
  EXPECT_EQ(d.last.start_route_to, 4);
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
