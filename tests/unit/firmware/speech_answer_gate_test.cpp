// Issue 24: one simulated visit in 154 was explained a wrong destination. What an answer must
// refer to, with synthetic events (no audio): the screen it was said to (its id, latched by
// the speech worker when the speech began), and not the guide's own prompt ("... please say
// yes or no") leaking through the echo canceller while it plays.
#include <gtest/gtest.h>

#include "firmware/guide/guide_state_machine.hpp"
#include "firmware/guide/speech_inputs.hpp"

namespace kiosk::firmware {
namespace {

constexpr int kDestinations = 6;

struct Visit {
  GuideStateMachine m{StateTimings{}, kDestinations};
  double now = 0;
  StateActions last;

  StateInputs base() const {
    StateInputs in;
    in.now_s = now;
    in.present = true;
    return in;
  }
  void tick(const StateInputs& in) { last = m.step(in); }
  void wait(double s) {
    for (double end = now + s; now < end; now += 1.0 / 30) tick(base());
  }
  void to_list() {
    tick(base());
    wait(3.2);
    ASSERT_EQ(m.state(), GuideState::kSelect);
  }
  void hear(std::initializer_list<int> candidates, std::uint32_t screen) {
    StateInputs in = base();
    for (int c : candidates) in.heard_candidates[in.heard_candidate_count++] = c;
    in.heard_screen = screen;
    in.heard_speech_start_s = now - 1.0;
    tick(in);
  }
  // An answer that began `began_ago` seconds ago, said to `screen`.
  void answer(SpokenAnswer a, std::uint32_t screen, double began_ago, float confidence, float playback, int pick = -1) {
    StateInputs in = base();
    in.heard_answer = a;
    in.heard_pick = pick;
    in.heard_screen = screen;
    in.heard_speech_start_s = now - began_ago;
    in.heard_confidence = confidence;
    in.heard_playback_share = playback;
    tick(in);
  }
};

TEST(SpeechAnswerGate, TheGuidesOwnPromptHeardAsYesConfirmsNothing) {
  Visit v;
  v.to_list();
  v.hear({4}, v.m.screen());  // misheard: the wrong destination 4 is proposed
  ASSERT_EQ(v.m.confirming(), 4);
  const std::uint32_t asking = v.m.screen();
  v.wait(2.0);  // "Museum? Please say yes or no." plays; its tail leaks through the canceller
  v.answer(SpokenAnswer::yes, asking, 1.0, 0.6f, 0.9f);  // begun 1 s after the screen, over the prompt
  EXPECT_EQ(v.last.start_route_to, -1) << "the guide's own 'yes' explained a destination nobody confirmed";
  EXPECT_EQ(v.m.state(), GuideState::kConfirm);
  v.wait(0.5);
  v.answer(SpokenAnswer::no, asking, 0.6, 0.9f, 0.0f);  // the visitor's own answer, after the prompt
  EXPECT_EQ(v.m.state(), GuideState::kSelect);
}

TEST(SpeechAnswerGate, AConfidentAnswerOverThePromptStillCounts) {  // barge-in stays possible
  Visit v;
  v.to_list();
  v.hear({2}, v.m.screen());
  const std::uint32_t asking = v.m.screen();
  v.wait(1.5);
  v.answer(SpokenAnswer::yes, asking, 0.5, 1.0f, 0.6f);
  EXPECT_EQ(v.last.start_route_to, 2);
}

// Seen in the simulation (en-us-nyc, the observatory): the guide's own "Did you mean: one,
// Student Dormitory; ..." came back through the canceller as the pick "one", confidence 1.00,
// wholly inside the playback; the visitor's "two" then answered a screen that asked no number.
TEST(SpeechAnswerGate, TheGuidesOwnNumberPicksNothing) {
  Visit v;
  v.to_list();
  v.hear({3, 1}, v.m.screen());
  ASSERT_TRUE(v.m.choosing());
  const std::uint32_t list = v.m.screen();
  v.wait(1.2);
  v.answer(SpokenAnswer::pick, list, 0.3, 1.0f, 1.0f, 0);  // the guide's "one"
  EXPECT_TRUE(v.m.choosing()) << "the guide's echo picked a candidate";
  v.wait(1.0);
  v.answer(SpokenAnswer::pick, list, 0.8, 1.0f, 0.71f, 1);  // the visitor's "two", barged in
  EXPECT_EQ(v.m.confirming(), 1);
  v.wait(1.5);
  v.answer(SpokenAnswer::yes, v.m.screen(), 0.5, 1.0f, 1.0f);  // "... say yes or no" echoed
  EXPECT_EQ(v.last.start_route_to, -1);
  v.answer(SpokenAnswer::yes, v.m.screen(), 0.5, 1.0f, 0.85f);
  EXPECT_EQ(v.last.start_route_to, 1);
}

TEST(SpeechAnswerGate, AYesSaidToThePreviousScreenConfirmsNotTheNewOne) {
  Visit v;
  v.to_list();
  v.hear({1}, v.m.screen());
  const std::uint32_t first = v.m.screen();
  v.wait(0.5);
  v.hear({3}, first);  // the guide's echo re-proposes, a new screen
  EXPECT_NE(v.m.screen(), first);
  EXPECT_EQ(v.m.confirming(), 3);
  v.wait(0.3);
  v.answer(SpokenAnswer::yes, v.m.screen(), 0.1, 1.0f, 0.0f);  // begun too soon after it showed
  EXPECT_EQ(v.last.start_route_to, -1);
  v.wait(1.2);
  // begun 1.2 s after the new screen by the stream clock's reckoning (a late detector, a
  // clock offset), but latched on the old screen: only the screen id tells it meant 1
  v.answer(SpokenAnswer::yes, first, 0.3, 1.0f, 0.0f);
  EXPECT_EQ(v.last.start_route_to, -1) << "a 'yes' meant for 1 confirmed 3";
  v.answer(SpokenAnswer::yes, v.m.screen(), 0.3, 1.0f, 0.0f);
  EXPECT_EQ(v.last.start_route_to, 3);
}

TEST(SpeechAnswerGate, ANumberSaidToTheListIsNotAYesToThePick) {
  Visit v;
  v.to_list();
  v.hear({0, 5, 2}, v.m.screen());
  ASSERT_TRUE(v.m.choosing());
  const std::uint32_t list = v.m.screen();
  v.wait(1.5);
  v.answer(SpokenAnswer::pick, list, 0.5, 1.0f, 0.0f, 1);  // "two"
  ASSERT_EQ(v.m.confirming(), 5);
  const std::uint32_t pick = v.m.screen();
  EXPECT_NE(pick, list) << "the pick to confirm is another question";
  v.wait(1.5);
  v.answer(SpokenAnswer::yes, list, 0.5, 1.0f, 0.0f);  // an answer that began while the list showed
  EXPECT_EQ(v.last.start_route_to, -1);
  v.answer(SpokenAnswer::yes, pick, 0.5, 1.0f, 0.0f);
  EXPECT_EQ(v.last.start_route_to, 5);
}

TEST(SpeechAnswerGate, ThePlainNoOfTheExplanationsEchoDoesNotStopIt) {
  Visit v;
  v.to_list();
  v.hear({2}, v.m.screen());
  v.wait(1.5);
  v.answer(SpokenAnswer::yes, v.m.screen(), 0.5, 1.0f, 0.0f);
  ASSERT_EQ(v.m.state(), GuideState::kExplain);
  v.wait(2.0);
  v.answer(SpokenAnswer::no, v.m.screen(), 0.5, 0.5f, 1.0f);  // "... not far, no stairs" while it speaks
  EXPECT_EQ(v.m.state(), GuideState::kExplain);
  v.answer(SpokenAnswer::no, v.m.screen(), 0.5, 0.9f, 0.0f);  // the visitor's
  EXPECT_EQ(v.m.state(), GuideState::kSelect);
  EXPECT_TRUE(v.last.stop_route);
}

TEST(SpeechAnswerGate, TakeSpeechCarriesScreenConfidenceAndPlayback) {
  SpeechEvent e;
  e.kind = SpeechEvent::Kind::answered;
  e.answer = speech::AnswerKind::yes;
  e.screen = 7;
  e.confidence = 0.4f;
  e.playback_share = 0.8f;
  e.speech_start_ns = 3'000'000'000;
  StateInputs in;
  take_speech(e, 1'000'000'000, in);
  EXPECT_EQ(in.heard_answer, SpokenAnswer::yes);
  EXPECT_EQ(in.heard_screen, 7u);
  EXPECT_FLOAT_EQ(in.heard_confidence, 0.4f);
  EXPECT_FLOAT_EQ(in.heard_playback_share, 0.8f);
  EXPECT_DOUBLE_EQ(in.heard_speech_start_s, 2.0);
}

}  // namespace
}  // namespace kiosk::firmware
