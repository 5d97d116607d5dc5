// What a visitor says back to the screen while a choice is on it: "yes / that's right / OK",
// "no / wrong", a candidate's number ("one", "number two", "the second"), or a destination
// again after a "no" or a carrier ("no, the library", "where is the library": a new request
// that interrupts; a bare name is not taken here, so that a misheard "okay" or the guide's
// own voice cannot become a destination on screen). Its own JSGF grammar, decoded by
// the same decoder as the requests (a second search), with the same phone loop as garbage:
//
//   public <utterance> = <reply> | <garbage>;
//   <reply> = [<opener>] (<yes> | <no> | <pick> | (<no> [please] [<prefix>] | <prefix>) [the] <destination>)
//   [<suffix>]; <yes> = yes | yeah | that's right | correct | ok | okay | ...;   <no> = no | wrong | not that one |
//   ...; <pick> = [number] (one | two | three) | the (first | second | third) [one];
//
// Pure: the dictionary comes in as a lookup (phrases whose words it lacks are left out).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "speech/grammar.hpp"

namespace kiosk::speech {

enum class AnswerKind : std::uint8_t { none, yes, no, pick };
std::string_view answer_name(AnswerKind k);  // "none", "yes", "no", "pick"

struct AnswerPhrase {
  std::vector<std::string> words;
  AnswerKind kind = AnswerKind::none;
  std::int32_t pick = -1;  // 0-based candidate number for AnswerKind::pick
};

struct AnswerGrammar {
  std::string jsgf;
  std::vector<AnswerPhrase> phrases;  // longest first
  std::vector<std::string> warnings;  // phrases left out ("'yep': not in the dictionary")
};

// The answer grammar around the request grammar's destination phrases and phone loop (the
// phone words must be in the decoder's dictionary already: load the request grammar first).
Result<AnswerGrammar> build_answer_grammar(const Grammar& requests, const PronunciationLookup& lookup,
                                           const GrammarOptions& options);

struct AnswerMatch {
  AnswerKind kind = AnswerKind::none;
  std::int32_t pick = -1;
  std::size_t first_word = 0, word_count = 0;
};

// The longest answer phrase in `words` ("not that one" is a no, not the pick "one").
AnswerMatch match_answer(std::span<const AnswerPhrase> phrases, std::span<const std::string> words);

}  // namespace kiosk::speech
