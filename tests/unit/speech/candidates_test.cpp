#include "speech/candidates.hpp"

#include <gtest/gtest.h>

#include "speech/answer.hpp"

namespace kiosk::speech {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  for (char c : text + " ") {
    if (c != ' ') {
      w.push_back(c);
    } else if (!w.empty()) {
      out.push_back(w), w.clear();
    }
  }
  return out;
}

// Three destinations; "gym" and "gate" sound alike at the start, "library" does not.
Grammar grammar() {
  Grammar g;
  g.phrases = {{split("main gate"), 0, split("M EY N G EY T")},
               {split("library"), 1, split("L AY B R EH R IY")},
               {split("gym"), 2, split("JH IH M")},
               {split("gate"), 0, split("G EY T")}};
  return g;
}

TEST(PhoneSimilarity, IsOneForTheSamePhonesAndFallsWithEdits) {
  const auto lib = split("L AY B R EH R IY");
  EXPECT_FLOAT_EQ(phone_similarity(lib, lib), 1.0f);
  const float vowel_swap = phone_similarity(split("L AY B R AH R IY"), lib);
  const float consonant_swap = phone_similarity(split("L AY P R EH R IY"), lib);
  const float dropped = phone_similarity(split("L AY B R IY"), lib);
  EXPECT_GT(vowel_swap, consonant_swap);
  EXPECT_GT(consonant_swap, dropped);
  EXPECT_LT(phone_similarity(split("JH IH M"), lib), 0.3f);
  EXPECT_EQ(phone_similarity({}, lib), 0.0f);
}

TEST(SlotPhones, TakesThePhonesAfterTheCarrierAndDropsThePlease) {
  const Grammar g = grammar();
  EXPECT_EQ(slot_phones(g, split("where is the ph_jh ph_ih ph_n please")), split("JH IH N"));
  EXPECT_EQ(slot_phones(g, split("take me to main gate")), split("M EY N G EY T"));
  EXPECT_EQ(slot_phones(g, split("ph_l ph_ay library")), split("L AY L AY B R EH R IY"));
  EXPECT_TRUE(slot_phones(g, split("where is the")).empty());
}

TEST(RankCandidates, AClearAcceptanceIsTheOnlyCandidate) {
  const Grammar g = grammar();
  Candidates c = rank_candidates(g, split("where is the library"), Verdict::accepted, 1, 0.9f, {});
  ASSERT_EQ(c.count, 1u);
  EXPECT_EQ(c.items[0].destination, 1);
  EXPECT_NEAR(c.doubt, 0.1f, 1e-6);
}

TEST(RankCandidates, ARejectedNameIsRankedByItsPhones) {
  const Grammar g = grammar();
  // The garbage loop beat "gym": its phones are still there.
  Candidates c = rank_candidates(g, split("where is the ph_jh ph_ih ph_m"), Verdict::garbage, -1, 0.0f, {});
  ASSERT_GE(c.count, 1u);
  EXPECT_EQ(c.items[0].destination, 2);
  // Nothing like any name: no candidate (ask again).
  c = rank_candidates(g, split("ph_s ph_ow ph_f ph_ah ph_s ph_t"), Verdict::garbage, -1, 0.0f, {});
  EXPECT_EQ(c.count, 0u);
  EXPECT_EQ(c.doubt, 1.0f);
}

TEST(RankCandidates, ADoubtfulAcceptanceComesFirstWithItsNeighbours) {
  const Grammar g = grammar();
  CandidateThresholds t;
  t.min_similarity = 0.3f;
  t.margin = 1.0f;
  // "gate" accepted with much garbage; the slot sounds like "gym" too.
  Candidates c = rank_candidates(g, split("ph_jh ph_ey ph_t"), Verdict::accepted, 0, 0.2f, t);
  ASSERT_GE(c.count, 2u);
  EXPECT_EQ(c.items[0].destination, 0);
  EXPECT_EQ(c.items[1].destination, 2);
  for (std::size_t i = 1; i < c.count; ++i) EXPECT_NE(c.items[i].destination, 0) << "each destination once";
  EXPECT_LE(c.count, kMaxCandidates);
}

TEST(Answers, TheLongestPhraseDecides) {
  auto g = build_answer_grammar(grammar(), [](const std::string&) { return std::optional<std::string>("AH"); }, {});
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(match_answer(g->phrases, split("yes please")).kind, AnswerKind::yes);
  EXPECT_EQ(match_answer(g->phrases, split("that's right")).kind, AnswerKind::yes);
  EXPECT_EQ(match_answer(g->phrases, split("not that one")).kind, AnswerKind::no);
  AnswerMatch two = match_answer(g->phrases, split("number two"));
  EXPECT_EQ(two.kind, AnswerKind::pick);
  EXPECT_EQ(two.pick, 1);
  EXPECT_EQ(match_answer(g->phrases, split("the first one")).pick, 0);
  EXPECT_EQ(match_answer(g->phrases, split("ph_aa ph_b")).kind, AnswerKind::none);
  EXPECT_NE(g->jsgf.find("<destination> = main gate | library | gym | gate;"), std::string::npos);
  EXPECT_NE(g->jsgf.find("<garbage> = <filler>+;"), std::string::npos);
}

TEST(Answers, PhrasesTheDictionaryLacksAreLeftOutWithAWarning) {
  auto lookup = [](const std::string& w) {
    return w == "yep" || w == "nope" ? std::nullopt : std::optional<std::string>("AH");
  };
  auto g = build_answer_grammar(grammar(), lookup, {});
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->jsgf.find("nope"), std::string::npos);
  ASSERT_FALSE(g->warnings.empty());
  EXPECT_NE(g->warnings[0].find("nope"), std::string::npos);
  auto none = build_answer_grammar(
      grammar(),
      [](const std::string& w) { return w == "no" || w == "yes" ? std::optional<std::string>("AH") : std::nullopt; },
      {});
  EXPECT_FALSE(none.ok()) << "no way to say a number";
}

}  // namespace
}  // namespace kiosk::speech
