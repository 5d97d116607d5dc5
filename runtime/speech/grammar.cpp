#include "speech/grammar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "speech/grammar_words.hpp"
#include "speech/speech_text.hpp"

namespace kiosk::speech {

namespace {

bool is_vowel(std::string_view phone) {
  static constexpr std::string_view kVowels[] = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER",
                                                 "EY", "IH", "IY", "OW", "OY", "UH", "UW"};
  return std::find(std::begin(kVowels), std::end(kVowels), phone) != std::end(kVowels);
}

// "JH IY M" -> {"JH", "IY", "M"}; "i'd like to" -> {"i'd", "like", "to"}.
std::vector<std::string> split_at_spaces(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string p; in >> p;) out.push_back(p);
  return out;
}

struct Builder {
  const PronunciationLookup& lookup;
  Grammar grammar;
  std::set<std::string> known_words;  // checked or added already
  std::vector<std::string> garbage_alternatives;
};

// True when the word can be spoken: in the dictionary, or glued from pieces (then added).
bool speakable(Builder& b, const std::string& word, const std::string& id) {
  if (b.known_words.count(word) || b.lookup(word)) return b.known_words.insert(word), true;
  std::string pieces;
  auto phones = pronunciation_from_pieces(word, b.lookup, &pieces);
  if (!phones) return false;
  b.grammar.added_words.push_back({word, *phones});
  b.grammar.warnings.push_back("destination '" + id + "': '" + word + "' is not in the dictionary; pronounced as " +
                               pieces);
  b.known_words.insert(word);
  return true;
}

// A speakable word's pronunciation: the dictionary's, or the one glued from pieces.
std::string word_phones(const Builder& b, const std::string& word) {
  if (auto p = b.lookup(word)) return *p;
  for (const AddedWord& a : b.grammar.added_words)
    if (a.word == word) return a.phones;
  return {};
}

void add_destination(Builder& b, const DestinationSpeech& d, std::int32_t index) {
  for (const std::string& text : d.texts) {
    std::vector<std::string> words = speech_words(text);
    if (words.empty()) continue;  // Japanese text: no English words
    bool ok = true;
    for (const std::string& w : words) {
      if (speakable(b, w, d.id)) continue;
      b.grammar.warnings.push_back("destination '" + d.id + "': '" + text + "' skipped: no pronunciation for '" + w +
                                   "'");
      ok = false;
      break;
    }
    if (!ok) continue;
    std::vector<std::string> phones;
    for (const std::string& w : words) {
      const std::vector<std::string> p = split_at_spaces(word_phones(b, w));
      phones.insert(phones.end(), p.begin(), p.end());
    }
    auto same = std::find_if(b.grammar.phrases.begin(), b.grammar.phrases.end(),
                             [&](const DestinationPhrase& p) { return p.words == words; });
    if (same == b.grammar.phrases.end()) {
      b.grammar.phrases.push_back({std::move(words), index, std::move(phones)});
    } else if (same->destination != index) {
      b.grammar.warnings.push_back("destination '" + d.id + "': '" + text +
                                   "' skipped: it names another destination too");
    }
  }
}

// Alternate pronunciations (GrammarOptions::vowel_variants) for the words of the destination
// phrases: several syllables, any phrase; one syllable, one-word phrases only (in a longer
// phrase the other words carry it: measured, no gain). Named after the dictionary's own
// alternates ("office(2)", or "cost(3)" when the dictionary has "cost(2)"); a variant the
// dictionary has already is left out. Words glued from pieces get none (one guess is enough).
void add_vowel_variants(Builder& b) {
  constexpr int kMaxAlternates = 9;
  std::set<std::string> done;
  for (const DestinationPhrase& p : b.grammar.phrases) {
    for (const std::string& word : p.words) {
      const auto phones = b.lookup(word);
      if (!phones) continue;
      std::vector<std::string> known = {*phones};
      int k = 2;
      for (; k <= kMaxAlternates; ++k) {
        auto alt = b.lookup(word + "(" + std::to_string(k) + ")");
        if (!alt) break;
        known.push_back(std::move(*alt));
      }
      const std::vector<std::string> ph = split_at_spaces(*phones);
      const auto vowels = std::count_if(ph.begin(), ph.end(), [](const std::string& x) { return is_vowel(x); });
      if (vowels == 1 && p.words.size() != 1) continue;
      if (!done.insert(word).second) continue;
      const std::vector<std::string> variants = vowel_variants(*phones, 3 + known.size());
      std::size_t added = 0;
      for (const std::string& v : variants) {
        if (added == 3 || k > kMaxAlternates) break;
        if (std::find(known.begin(), known.end(), v) != known.end()) continue;
        b.grammar.added_words.push_back({word + "(" + std::to_string(k++) + ")", v});
        ++added;
      }
    }
  }
}

std::string alternatives(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : " | ") + item;
  return out;
}

std::vector<std::string> filler_alternatives(Builder& b, GarbageKind kind) {
  std::set<std::string> destination_words;
  for (const DestinationPhrase& p : b.grammar.phrases) destination_words.insert(p.words.begin(), p.words.end());
  std::vector<std::string> out;
  if (kind == GarbageKind::words || kind == GarbageKind::words_and_phones) {
    for (std::string_view w : filler_words()) {
      std::string word(w);
      if (!destination_words.count(word) && b.lookup(word)) out.push_back(word);
    }
  }
  if (kind == GarbageKind::phones || kind == GarbageKind::words_and_phones) {
    for (std::string_view phone : model_phones()) {
      out.push_back(phone_word(phone));
      b.grammar.added_words.push_back({out.back(), std::string(phone)});
    }
  }
  return out;
}

// JSGF weights in plain decimals with enough digits: sphinxbase reads no exponents, and
// std::to_string would print 1e-10 as 0.000000.
std::string weight_text(double w) {
  char text[80];
  std::snprintf(text, sizeof text, "%.*f", w >= 1.0 ? 0 : std::min(60, 2 - int(std::floor(std::log10(w)))), w);
  return text;
}

std::vector<std::string> to_strings(std::span<const std::string_view> words) { return {words.begin(), words.end()}; }

std::string jsgf_text(Builder& b, const GrammarOptions& options) {
  std::vector<std::string> names;
  for (const DestinationPhrase& p : b.grammar.phrases) names.push_back(join_words(p.words));
  const std::vector<std::string> fillers = filler_alternatives(b, options.garbage);
  b.garbage_alternatives = fillers;
  std::string top = "<request>";
  if (!fillers.empty()) top = "<request> | <garbage>";
  // The weight goes on every filler word: sphinxbase does not normalise the weights of a rule's
  // alternatives and ignores them on the epsilon arcs of rule references, so a word's own
  // weight is what gives each garbage word its cost (log weight x language weight).
  std::vector<std::string> weighted;
  for (const std::string& f : fillers) weighted.push_back("/" + weight_text(options.garbage_weight) + "/ " + f);
  std::string text = "#JSGF V1.0;\ngrammar kiosk;\n";
  text += "public <utterance> = " + top + ";\n";
  // With a garbage loop, the destination slot has it as an alternative too: a carrier phrase
  // around something that is no destination ("where is my phone") then names nothing.
  const bool slot = !fillers.empty() && options.garbage_in_destination_slot;
  const std::string opener = options.openers ? "[<opener>] " : "";
  text += "<request> = " + opener + "[please] [<prefix>] [the] " +
          (slot ? "(<destination> | <garbage>)" : "<destination>") + " [<suffix>];\n";
  if (options.openers) text += "<opener> = " + alternatives(to_strings(request_openers())) + ";\n";
  text += "<prefix> = " + alternatives(to_strings(carrier_prefixes())) + ";\n";
  text += "<suffix> = " + alternatives(to_strings(carrier_suffixes())) + ";\n";
  text += "<destination> = " + alternatives(names) + ";\n";
  if (!fillers.empty()) text += "<garbage> = <filler>+;\n<filler> = " + alternatives(weighted) + ";\n";
  return text;
}

}  // namespace

std::vector<std::string> vowel_variants(const std::string& phones, std::size_t max_variants) {
  static constexpr std::pair<std::string_view, std::string_view> kPartners[] = {
      {"IH", "IY"}, {"IY", "IH"}, {"EH", "EY"}, {"EY", "EH"}, {"UH", "UW"}, {"UW", "UH"}};
  const std::vector<std::string> ph = split_at_spaces(phones);
  std::vector<std::size_t> vowel_at;
  for (std::size_t i = 0; i < ph.size(); ++i)
    if (is_vowel(ph[i])) vowel_at.push_back(i);
  std::vector<std::string> out;
  if (vowel_at.empty() || max_variants == 0) return out;
  if (vowel_at.size() == 1) {
    for (const auto& [from, to] : kPartners) {
      if (ph[vowel_at[0]] != from) continue;
      std::vector<std::string> v = ph;
      v[vowel_at[0]] = std::string(to);
      out.push_back(join_words(v));
    }
    return out;
  }
  // The phones that may change and their other sound; then every combination but "none changed"
  // (a binary count, the last of them changing fastest).
  std::vector<std::pair<std::size_t, std::string>> choices;
  for (std::size_t i = 0; i < ph.size(); ++i) {
    if (ph[i] == "AH") choices.push_back({i, "IH"});
    else if (ph[i] == "AO" && (i + 1 == ph.size() || ph[i + 1] != "R")) choices.push_back({i, "AA"});
  }
  const std::size_t n = std::min<std::size_t>(choices.size(), 16);
  for (std::uint32_t mask = 1; mask < (1u << n) && out.size() < max_variants; ++mask) {
    std::vector<std::string> v = ph;
    for (std::size_t c = 0; c < n; ++c)
      if (mask & (1u << (n - 1 - c))) v[choices[c].first] = choices[c].second;
    out.push_back(join_words(v));
  }
  return out;
}

std::string jsgf_weight(double weight) { return weight_text(weight); }
std::string jsgf_alternatives(const std::vector<std::string>& items) { return alternatives(items); }

std::string phone_word(std::string_view phone) {
  std::string word = "ph_";
  for (char c : phone) word.push_back(c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c);
  return word;
}

std::optional<std::string> pronunciation_from_pieces(const std::string& word, const PronunciationLookup& lookup,
                                                     std::string* pieces_out) {
  // best[i]: fewest pieces spelling word[0, i); from[i]: where the last piece starts.
  const std::size_t n = word.size();
  constexpr int kNoWay = std::numeric_limits<int>::max();
  std::vector<int> best(n + 1, kNoWay);
  std::vector<std::size_t> from(n + 1, 0);
  std::vector<std::string> phones(n + 1);
  best[0] = 0;
  for (std::size_t end = 1; end <= n; ++end) {
    for (std::size_t start = 0; start < end; ++start) {
      if (best[start] == kNoWay || best[start] + 1 >= best[end]) continue;
      auto p = lookup(word.substr(start, end - start));
      if (!p) continue;
      best[end] = best[start] + 1;
      from[end] = start;
      phones[end] = *p;
    }
  }
  if (best[n] == kNoWay || best[n] < 2) return std::nullopt;
  std::string result, pieces;
  for (std::size_t end = n; end > 0; end = from[end]) {
    result = phones[end] + (result.empty() ? "" : " " + result);
    pieces = word.substr(from[end], end - from[end]) + (pieces.empty() ? "" : "+" + pieces);
  }
  if (pieces_out) *pieces_out = pieces;
  return result;
}

Result<Grammar> build_grammar(std::span<const DestinationSpeech> destinations, const PronunciationLookup& lookup,
                              const GrammarOptions& options) {
  Builder b{lookup, {}, {}};
  for (std::size_t i = 0; i < destinations.size(); ++i) add_destination(b, destinations[i], std::int32_t(i));
  if (b.grammar.phrases.empty()) return make_error("grammar: no destination has a phrase the dictionary can say");
  std::stable_sort(
      b.grammar.phrases.begin(), b.grammar.phrases.end(),
      [](const DestinationPhrase& x, const DestinationPhrase& y) { return x.words.size() > y.words.size(); });
  if (options.vowel_variants) add_vowel_variants(b);
  b.grammar.jsgf = jsgf_text(b, options);
  std::set<std::string> request_words;
  for (const DestinationPhrase& p : b.grammar.phrases) request_words.insert(p.words.begin(), p.words.end());
  for (auto list : {request_openers(), carrier_prefixes(), carrier_suffixes()})
    for (std::string_view carrier : list)
      for (const std::string& w : split_at_spaces(std::string(carrier)))
        request_words.insert(w);  // as in the JSGF: "i'd"
  request_words.insert({"please", "the"});
  for (const std::string& w : b.garbage_alternatives)
    if (!request_words.count(w)) b.grammar.garbage_words.push_back(w);
  std::sort(b.grammar.garbage_words.begin(), b.grammar.garbage_words.end());
  return std::move(b.grammar);
}

}  // namespace kiosk::speech
