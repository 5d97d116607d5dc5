#include "speech/grammar_words.hpp"

namespace kiosk::speech {

namespace {

constexpr std::string_view kPrefixes[] = {
    "take me to", "please take me to", "where is", "where are", "how do i get to", "how can i get to", "how do i go to",
    "i want to go to", "i would like to go to", "i need to go to", "i am looking for", "i need", "show me",
    "can you show me", "please show me", "go to", "directions to", "the way to", "which way to", "where can i find",
    "guide me to", "lead me to", "find", "to",
    // as they are said: contracted, or asked a little further round
    "i'm looking for", "i'd like to go to", "what's the way to", "could you show me", "can you tell me the way to",
    "could you tell me the way to", "how do i find", "how can i find"};

// How people open a question to a stranger; without them the opener's phones went to the
// garbage loop and "excuse me, where is the main gate" was rejected as mostly garbage.
// Hesitations ("um", "uh") are left out: free words that sound like one vowel would take the
// garbage loop's place in front of out-of-grammar speech.
constexpr std::string_view kOpeners[] = {"excuse me",   "pardon me", "sorry", "hello",        "hello there",
                                         "hi",          "hi there",  "hey",   "good morning", "good afternoon",
                                         "good evening"};

constexpr std::string_view kSuffixes[] = {"please", "thank you", "thanks"};

// Frequent English words (function words, everyday verbs and nouns). Chosen as a generic list,
// not from the out-of-grammar test phrases.
constexpr std::string_view kFillers[] = {
    "a",     "about", "after", "again", "all",     "also",  "am",     "an",    "and",     "any",   "are",   "as",
    "at",    "back",  "bad",   "be",    "because", "been",  "before", "best",  "better",  "big",   "bit",   "but",
    "buy",   "by",    "call",  "came",  "can",     "come",  "could",  "day",   "did",     "do",    "does",  "done",
    "down",  "each",  "eat",   "even",  "every",   "feel",  "few",    "for",   "friend",  "from",  "get",   "give",
    "go",    "going", "good",  "got",   "great",   "had",   "has",    "have",  "he",      "hello", "help",  "her",
    "here",  "hi",    "him",   "his",   "home",    "hot",   "how",    "i",     "if",      "in",    "into",  "is",
    "it",    "just",  "keep",  "know",  "last",    "left",  "life",   "like",  "little",  "long",  "look",  "lot",
    "make",  "man",   "many",  "may",   "me",      "mean",  "money",  "more",  "morning", "most",  "much",  "must",
    "my",    "name",  "need",  "never", "new",     "nice",  "night",  "no",    "not",     "now",   "of",    "off",
    "oh",    "ok",    "old",   "on",    "one",     "only",  "or",     "other", "our",     "out",   "over",  "people",
    "phone", "play",  "put",   "rain",  "really",  "right", "said",   "say",   "see",     "she",   "so",    "some",
    "sorry", "still", "talk",  "tell",  "than",    "that",  "the",    "their", "them",    "then",  "there", "they",
    "thing", "think", "this",  "time",  "today",   "too",   "two",    "up",    "us",      "very",  "want",  "was",
    "water", "way",   "we",    "well",  "what",    "when",  "which",  "who",   "why",     "will",  "with",  "work",
    "would", "year",  "yes",   "you",   "your"};

constexpr std::string_view kPhones[] = {"AA", "AE", "AH", "AO", "AW", "AY", "B",  "CH", "D", "DH", "EH", "ER", "EY",
                                        "F",  "G",  "HH", "IH", "IY", "JH", "K",  "L",  "M", "N",  "NG", "OW", "OY",
                                        "P",  "R",  "S",  "SH", "T",  "TH", "UH", "UW", "V", "W",  "Y",  "Z",  "ZH"};

}  // namespace

std::span<const std::string_view> carrier_prefixes() { return kPrefixes; }
std::span<const std::string_view> request_openers() { return kOpeners; }
std::span<const std::string_view> carrier_suffixes() { return kSuffixes; }
std::span<const std::string_view> filler_words() { return kFillers; }
std::span<const std::string_view> model_phones() { return kPhones; }

}  // namespace kiosk::speech
