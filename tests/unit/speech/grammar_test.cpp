#include "speech/grammar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "map_fixture.hpp"
#include "speech/destination_speech.hpp"
#include "speech/speech_text.hpp"

namespace kiosk::speech {
namespace {

// A stand-in dictionary: every word in `known` has a one-phone pronunciation.
PronunciationLookup dictionary(std::map<std::string, std::string> known) {
  return [known](const std::string& w) -> std::optional<std::string> {
    auto it = known.find(w);
    if (it == known.end()) return std::nullopt;
    return it->second;
  };
}

// Says yes to every plain word (tests that are not about the dictionary).
PronunciationLookup any_word() {
  return [](const std::string&) -> std::optional<std::string> { return std::string("AH"); };
}

map::testing::TestMap small_map() {
  using namespace map::testing;
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}}, {{"a", "b"}, {"b", "c"}}, "a");
  add_destination(s, "library", "b", "Central Library", "中央図書館", {"books", "としょかん"});
  add_destination(s, "cafeteria", "c", "Student Cafeteria", "学生食堂", {"lunch", "Dining-Hall"});
  return compile_or_fail(s);
}

TEST(SpeechWords, LowercasesAndSplitsAtPunctuation) {
  EXPECT_EQ(speech_words("Campus-mae Station"), (std::vector<std::string>{"campus", "mae", "station"}));
  EXPECT_EQ(speech_words("  the Gym, please! "), (std::vector<std::string>{"the", "gym", "please"}));
  EXPECT_EQ(speech_words("I'm here"), (std::vector<std::string>{"im", "here"}));
}

TEST(SpeechWords, JapaneseTextHasNoEnglishWords) {
  EXPECT_TRUE(speech_words("中央図書館").empty());
  EXPECT_TRUE(speech_words("としょかん").empty());
}

TEST(DestinationSpeech, TakesNameAliasesAndIdInMapOrder) {
  auto m = small_map();
  auto d = destination_speech(m.view);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].id, "library");
  EXPECT_EQ(d[0].texts, (std::vector<std::string>{"Central Library", "books", "としょかん", "library"}));
  EXPECT_EQ(d[1].texts.front(), "Student Cafeteria");
}

TEST(Grammar, JsgfHasCarrierPhrasesDestinationsAndGarbage) {
  auto m = small_map();
  GrammarOptions o;
  o.garbage = GarbageKind::words;
  o.garbage_weight = 0.001;
  auto g = build_grammar(destination_speech(m.view), any_word(), o);
  ASSERT_TRUE(g) << g.error().message;
  const std::string& j = g->jsgf;
  EXPECT_NE(j.find("<filler> = /0.00100/ "), std::string::npos);  // every garbage word carries the weight
  EXPECT_TRUE(std::binary_search(g->garbage_words.begin(), g->garbage_words.end(), "what"));
  EXPECT_FALSE(std::binary_search(g->garbage_words.begin(), g->garbage_words.end(), "the"));    // a carrier word
  EXPECT_FALSE(std::binary_search(g->garbage_words.begin(), g->garbage_words.end(), "hello"));  // an opener
  EXPECT_EQ(j.rfind("#JSGF V1.0;\ngrammar kiosk;\n", 0), 0u);
  EXPECT_NE(j.find("public <utterance> = <request> | <garbage>;"), std::string::npos);
  EXPECT_NE(j.find("<request> = [<opener>] [please] [<prefix>] [the] (<destination> | <garbage>) [<suffix>];"),
            std::string::npos);
  EXPECT_NE(j.find("take me to"), std::string::npos);
  EXPECT_NE(j.find("where is"), std::string::npos);
  EXPECT_NE(j.find(" | i'd like to go to | "), std::string::npos);  // contracted, as cmudict spells it
  EXPECT_NE(j.find("<suffix> = please"), std::string::npos);
  for (const char* name : {"central library", "books", "student cafeteria", "lunch", "dining hall", "library"})
    EXPECT_NE(j.find(name), std::string::npos) << name;
  EXPECT_EQ(j.find("図書館"), std::string::npos);
  EXPECT_EQ(j.find("Dining"), std::string::npos);  // lowercased
  EXPECT_NE(j.find("<garbage> = <filler>+;"), std::string::npos);
}

TEST(Grammar, ARequestMayOpenPolitely) {
  auto m = small_map();
  auto g = build_grammar(destination_speech(m.view), any_word(), {});
  ASSERT_TRUE(g);
  EXPECT_NE(g->jsgf.find("<opener> = excuse me | "), std::string::npos);
  EXPECT_NE(g->jsgf.find(" | good morning | "), std::string::npos);
  GrammarOptions o;
  o.openers = false;
  auto plain = build_grammar(destination_speech(m.view), any_word(), o);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->jsgf.find("<opener>"), std::string::npos);
  EXPECT_NE(plain->jsgf.find("<request> = [please] [<prefix>]"), std::string::npos);
}

TEST(Grammar, PhrasesComeLongestFirstWithTheirDestination) {
  auto m = small_map();
  auto g = build_grammar(destination_speech(m.view), any_word(), {});
  ASSERT_TRUE(g);
  ASSERT_GE(g->phrases.size(), 2u);
  EXPECT_EQ(g->phrases[0].words.size(), 2u);
  EXPECT_EQ(g->phrases.back().words.size(), 1u);
  for (const DestinationPhrase& p : g->phrases)
    if (join_words(p.words) == "lunch") {
      EXPECT_EQ(p.destination, 1);
    }
}

TEST(Grammar, WithoutGarbageTheTopRuleIsTheRequest) {
  auto m = small_map();
  GrammarOptions o;
  o.garbage = GarbageKind::none;
  auto g = build_grammar(destination_speech(m.view), any_word(), o);
  ASSERT_TRUE(g);
  EXPECT_NE(g->jsgf.find("public <utterance> = <request>;"), std::string::npos);
  EXPECT_EQ(g->jsgf.find("<garbage>"), std::string::npos);
}

TEST(Grammar, FillerLoopLeavesOutDestinationWords) {
  std::vector<DestinationSpeech> d = {{"home", {"Home"}}, {"help", {"help desk"}}};
  GrammarOptions o;
  o.garbage = GarbageKind::words;
  auto g = build_grammar(d, any_word(), o);
  ASSERT_TRUE(g);
  const std::string filler = g->jsgf.substr(g->jsgf.find("<filler> ="));
  EXPECT_EQ(filler.find(" home "), std::string::npos);
  EXPECT_EQ(filler.find(" help "), std::string::npos);
  EXPECT_NE(filler.find(" hello "), std::string::npos);
}

TEST(Grammar, PhoneLoopGarbageAddsOneWordPerPhone) {
  std::vector<DestinationSpeech> d = {{"gym", {"gym"}}};
  GrammarOptions o;
  o.garbage = GarbageKind::phones;
  auto g = build_grammar(d, any_word(), o);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->added_words.size(), 39u);
  EXPECT_EQ(g->added_words.front().word, "ph_aa");
  EXPECT_EQ(g->added_words.front().phones, "AA");
  EXPECT_NE(g->jsgf.find("ph_zh"), std::string::npos);
  EXPECT_EQ(g->garbage_words.size(), 39u);
  EXPECT_NE(g->jsgf.find("/0.0000000100/ ph_aa"), std::string::npos);  // the default weight, 1e-8
}

TEST(Grammar, UnknownWordIsGluedFromDictionaryPiecesWithAWarning) {
  std::vector<DestinationSpeech> d = {{"station", {"eki"}}};
  GrammarOptions o;
  o.garbage = GarbageKind::none;
  auto g = build_grammar(d, dictionary({{"e", "IY"}, {"ki", "K IY"}, {"ek", "EH K"}}), o);
  ASSERT_TRUE(g) << g.error().message;
  ASSERT_EQ(g->added_words.size(), 1u);
  EXPECT_EQ(g->added_words[0].word, "eki");
  EXPECT_EQ(g->added_words[0].phones, "IY K IY");
  ASSERT_EQ(g->warnings.size(), 1u);
  EXPECT_NE(g->warnings[0].find("destination 'station'"), std::string::npos);
  EXPECT_NE(g->warnings[0].find("e+ki"), std::string::npos);
}

TEST(Grammar, UnpronounceablePhraseIsSkippedNamingTheDestination) {
  std::vector<DestinationSpeech> d = {{"lab", {"lab", "xq lab"}}};
  auto g = build_grammar(d, dictionary({{"lab", "L AE B"}}), {});
  ASSERT_TRUE(g);
  EXPECT_EQ(g->phrases.size(), 1u);
  ASSERT_EQ(g->warnings.size(), 1u);
  EXPECT_EQ(g->warnings[0], "destination 'lab': 'xq lab' skipped: no pronunciation for 'xq'");
}

TEST(Grammar, PhraseNamingTwoDestinationsStaysWithTheFirst) {
  std::vector<DestinationSpeech> d = {{"a", {"Hall"}}, {"b", {"hall", "annex"}}};
  auto g = build_grammar(d, any_word(), {});
  ASSERT_TRUE(g);
  for (const DestinationPhrase& p : g->phrases)
    if (join_words(p.words) == "hall") {
      EXPECT_EQ(p.destination, 0);
    }
  ASSERT_EQ(g->warnings.size(), 1u);
  EXPECT_NE(g->warnings[0].find("names another destination"), std::string::npos);
}

TEST(Grammar, NoSpeakablePhraseIsAnError) {
  std::vector<DestinationSpeech> d = {{"eki", {"駅"}}};
  auto g = build_grammar(d, any_word(), {});
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("no destination"), std::string::npos);
}

TEST(Pieces, FewestPiecesWinAndAWholeWordIsNoPieces) {
  auto lookup = dictionary({{"book", "B UH K"}, {"store", "S T AO R"}, {"b", "B IY"}, {"oo", "UW"}});
  std::string pieces;
  auto p = pronunciation_from_pieces("bookstore", lookup, &pieces);
  ASSERT_TRUE(p);
  EXPECT_EQ(pieces, "book+store");
  EXPECT_EQ(*p, "B UH K S T AO R");
  EXPECT_FALSE(pronunciation_from_pieces("book", lookup));  // a dictionary word needs no pieces
  EXPECT_FALSE(pronunciation_from_pieces("zzz", lookup));
}

TEST(Grammar, VowelVariantsOfOneSyllableSwapTheVowelForItsTenseLaxPartner) {
  using V = std::vector<std::string>;
  EXPECT_EQ(vowel_variants("JH IH M"), V{"JH IY M"});
  EXPECT_EQ(vowel_variants("F IY L D"), V{"F IH L D"});
  EXPECT_EQ(vowel_variants("HH EH L TH"), V{"HH EY L TH"});
  EXPECT_EQ(vowel_variants("B UH K S"), V{"B UW K S"});
  EXPECT_TRUE(vowel_variants("AA R T").empty());  // no partner
  EXPECT_TRUE(vowel_variants("S T").empty());     // no vowel
}

TEST(Grammar, VowelVariantsOfSeveralSyllablesReduceAhAndMergeAo) {
  using V = std::vector<std::string>;
  EXPECT_EQ(vowel_variants("AO F AH S"), (V{"AO F IH S", "AA F AH S", "AA F IH S"}));
  EXPECT_EQ(vowel_variants("AO F AH S", 1), V{"AO F IH S"});
  EXPECT_EQ(vowel_variants("S P AO R T S AH"), V{"S P AO R T S IH"});  // AO before R stays
  EXPECT_TRUE(vowel_variants("K L IH N IH K").empty());
}

TEST(Grammar, OneSyllableOneWordPhrasesGetAnAlternatePronunciation) {
  std::vector<DestinationSpeech> d = {{"gym", {"gym", "sports hall"}}, {"pond", {"the pond"}}};
  GrammarOptions o;
  o.garbage = GarbageKind::none;
  auto lookup = dictionary({{"gym", "JH IH M"},
                            {"sports", "S P AO R T S"},
                            {"hall", "HH AO L"},
                            {"the", "DH AH"},
                            {"pond", "P AA N D"},
                            {"pond(2)", "P AO N D"}});
  auto g = build_grammar(d, lookup, o);
  ASSERT_TRUE(g);
  ASSERT_EQ(g->added_words.size(), 1u);  // "the pond", "sports hall": one-syllable words of longer phrases
  EXPECT_EQ(g->added_words[0].word, "gym(2)");
  EXPECT_EQ(g->added_words[0].phones, "JH IY M");
  o.vowel_variants = false;
  EXPECT_TRUE(build_grammar(d, lookup, o)->added_words.empty());
  o.vowel_variants = true;
  // the next free alternate, and none when the dictionary has the variant already
  auto g2 = build_grammar(std::vector<DestinationSpeech>{{"gym", {"gym"}}},
                          dictionary({{"gym", "JH IH M"}, {"gym(2)", "G IH M"}}), o);
  ASSERT_EQ(g2->added_words.size(), 1u);
  EXPECT_EQ(g2->added_words[0].word, "gym(3)");
  auto g3 = build_grammar(std::vector<DestinationSpeech>{{"gym", {"gym"}}},
                          dictionary({{"gym", "JH IH M"}, {"gym(2)", "JH IY M"}}), o);
  EXPECT_TRUE(g3->added_words.empty());
}

}  // namespace
}  // namespace kiosk::speech
