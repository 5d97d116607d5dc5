// The recognition grammar (JSGF) generated from the map's destinations:
//
//   public <utterance> = <request> | <garbage>;
//   <request> = [<opener>] [please] [<prefix>] [the] (<destination> | <garbage>) [<suffix>];
//   <opener> = excuse me | hello | ... ;                         ("excuse me, where is the gym")
//   <destination> = central library | library | books | ... ;   (names and speech aliases)
//   <garbage> = <filler>+;   <filler> = /W/ hello | /W/ what | ...   (common words, a phone
//                                                                   loop, or both)
//
// A JSGF grammar always returns some path; the garbage alternative gives out-of-grammar speech
// a path that names no destination. Every word is lowercase ASCII; a word the dictionary lacks
// gets a pronunciation glued from dictionary pieces ("eki" = "ek" + "i"), or the phrase is
// skipped with a warning naming the destination. Pure: the dictionary comes in as a lookup.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::speech {

// What a destination may be called: its id and the raw texts (English name, aliases).
struct DestinationSpeech {
  std::string id;
  std::vector<std::string> texts;
};

// One spoken phrase of a destination, as grammar words.
struct DestinationPhrase {
  std::vector<std::string> words;
  std::int32_t destination = -1;    // index into the DestinationSpeech list (= map destinations)
  std::vector<std::string> phones;  // the words' first pronunciations, in order ("L AY B R EH R IY")
};

// A word added to the decoder's dictionary before the grammar is loaded.
struct AddedWord {
  std::string word;
  std::string phones;  // "EH K AY"
};

enum class GarbageKind { none, words, phones, words_and_phones };

struct GrammarOptions {
  GarbageKind garbage = GarbageKind::phones;
  // JSGF weight of every garbage word (a probability-like cost per word or phone of the loop):
  // higher rejects more, and takes more in-grammar requests with it.
  bool garbage_in_destination_slot = true;  // "(<destination> | <garbage>)" after the carrier
  double garbage_weight = 1e-8;             // tuned on the "tune" split (README)
  // Alternate pronunciations of destination words, generated from the dictionary's own by
  // general vowel rules (vowel_variants()): a one-word phrase of one syllable ("gym", "field")
  // also gets its vowel's tense/lax partner; a word of several syllables gets its unstressed
  // AH as IH and AO (not before R) as AA (the cot-caught merger): "office" AO F AH S also as
  // AA F AH S, AO F IH S, AA F IH S. Measured on the tune split (README).
  bool vowel_variants = true;
  // Openers before the request ("excuse me", "hello": grammar_words.hpp).
  bool openers = true;
};

struct Grammar {
  std::string jsgf;
  std::vector<DestinationPhrase> phrases;  // longest first, for matching a hypothesis
  std::vector<AddedWord> added_words;      // pieces-glued words, alternates ("gym(2)"), phone words
  std::vector<std::string> garbage_words;  // sorted: words only the garbage loop has
  std::vector<std::string> warnings;       // "destination 'station': 'eki' built from pieces ek+i"
};

// The first pronunciation of a word in the decoder's dictionary, or nothing.
using PronunciationLookup = std::function<std::optional<std::string>(const std::string& word)>;

// Fails only when no destination has a speakable phrase.
Result<Grammar> build_grammar(std::span<const DestinationSpeech> destinations, const PronunciationLookup& lookup,
                              const GrammarOptions& options);

// A pronunciation glued from the fewest dictionary pieces that spell `word`, or nothing.
std::optional<std::string> pronunciation_from_pieces(const std::string& word, const PronunciationLookup& lookup,
                                                     std::string* pieces_out = nullptr);

// Other ways to say a word's pronunciation (phones separated by spaces, no stress marks), at
// most `max_variants`, the pronunciation itself never among them:
//   - one vowel: swapped for its tense/lax partner (IH<->IY, EH<->EY, UH<->UW; others: none);
//   - several vowels: every combination of AH -> IH (a reduced vowel said as [I]) and AO -> AA
//     where no R follows (the cot-caught merger), in order, the rightmost phone varying first.
std::vector<std::string> vowel_variants(const std::string& phones, std::size_t max_variants = 3);

// The word used in the grammar for a phone of the phone loop ("AA" -> "ph_aa").
std::string phone_word(std::string_view phone);
// A JSGF weight as sphinxbase reads it: plain decimals, no exponent (1e-8 -> "0.0000000100").
std::string jsgf_weight(double weight);
// "a | b | c".
std::string jsgf_alternatives(const std::vector<std::string>& items);

}  // namespace kiosk::speech
