#include "speech/rejection.hpp"

#include <gtest/gtest.h>

namespace kiosk::speech {
namespace {

std::vector<DestinationPhrase> phrases() {
  // longest first, as build_grammar() orders them
  return {{{"main", "library"}, 0}, {{"student", "cafeteria"}, 1}, {{"library"}, 0}, {{"lunch"}, 1}};
}

std::vector<std::string> words(std::initializer_list<const char*> w) { return {w.begin(), w.end()}; }

UtteranceEvidence confident(std::int32_t destination) {
  UtteranceEvidence e;
  e.match = {destination, 0, 1};
  e.speech_ms = 900;
  e.destination_ms = 400;
  e.garbage_ms = 60;
  return e;
}

TEST(Match, FindsThePhraseInsideCarrierWords) {
  auto p = phrases();
  PhraseMatch m = match_destination(p, words({"take", "me", "to", "the", "student", "cafeteria", "please"}));
  EXPECT_EQ(m.destination, 1);
  EXPECT_EQ(m.first_word, 4u);
  EXPECT_EQ(m.word_count, 2u);
}

TEST(Match, LongestPhraseWins) {
  auto p = phrases();
  PhraseMatch m = match_destination(p, words({"where", "is", "the", "main", "library"}));
  EXPECT_EQ(m.destination, 0);
  EXPECT_EQ(m.word_count, 2u);
}

TEST(Match, GarbageWordsNameNothing) {
  auto p = phrases();
  EXPECT_EQ(match_destination(p, words({"what", "time", "is", "it"})).destination, -1);
  EXPECT_EQ(match_destination(p, {}).destination, -1);
  EXPECT_EQ(match_destination(p, words({"main"})).destination, -1);  // half a phrase
}

TEST(Judge, ConfidentMatchIsAccepted) { EXPECT_EQ(judge(confident(1), {}), Verdict::accepted); }

TEST(Judge, NoDestinationIsGarbage) { EXPECT_EQ(judge(confident(-1), {}), Verdict::garbage); }

TEST(Judge, ShortSpeechIsRejected) {
  UtteranceEvidence e = confident(0);
  e.speech_ms = 100;
  EXPECT_EQ(judge(e, {}), Verdict::too_short);
}

TEST(Judge, ShortDestinationIsRejected) {
  UtteranceEvidence e = confident(0);
  e.destination_ms = 100;
  EXPECT_EQ(judge(e, {}), Verdict::destination_too_short);
}

TEST(Judge, MostlyGarbageIsRejectedEvenWhenItEndsInADestination) {
  UtteranceEvidence e = confident(0);
  e.garbage_ms = 400;  // of 900
  EXPECT_EQ(judge(e, {}), Verdict::mostly_garbage);
  RejectionThresholds lenient;
  lenient.max_garbage_share = 0.5f;
  EXPECT_EQ(judge(e, lenient), Verdict::accepted);
}

TEST(Confidence, IsTheUnusedGarbageAllowance) {
  UtteranceEvidence e = confident(0);
  e.garbage_ms = 0;
  EXPECT_FLOAT_EQ(confidence(e, {}, Verdict::accepted), 1.0f);
  e.garbage_ms = 135;  // 15 % of 900 ms: half the 30 % allowance
  EXPECT_NEAR(confidence(e, {}, Verdict::accepted), 0.5f, 1e-5f);
  e.garbage_ms = 400;
  EXPECT_FLOAT_EQ(confidence(e, {}, Verdict::accepted), 0.0f);
}

TEST(Confidence, RejectedIsZero) {
  EXPECT_FLOAT_EQ(confidence(confident(0), {}, Verdict::mostly_garbage), 0.0f);
  EXPECT_FLOAT_EQ(confidence(confident(-1), {}, Verdict::garbage), 0.0f);
}

TEST(Judge, VerdictsHaveNames) {
  EXPECT_EQ(verdict_name(Verdict::accepted), "accepted");
  EXPECT_EQ(verdict_name(Verdict::mostly_garbage), "mostly_garbage");
}

}  // namespace
}  // namespace kiosk::speech
