// Deciding what an utterance selects: which destination phrase the decoder's words contain, and
// whether to believe it. Pure functions over plain values (unit-tested without a decoder).
//
// Evidence, in the order it is checked:
//   - the garbage path: the words name no destination (the grammar's garbage loop won);
//   - the garbage share: sphinxbase compiles the loop so that garbage may also come before a
//     request ("ph_dh ph_iy where is eki"), so the time spent in garbage words is measured and
//     an utterance that is mostly garbage is rejected even when it ends in a destination;
//   - the speech length (a cough or a door);
//   - the destination's own length (a name "heard" in 100 ms of a longer noise).
// What did not work (measured, runtime/speech/README.md): pocketsphinx 5prealpha's posterior
// (ps_get_prob, ps_seg_prob) is 1 with a JSGF search (with -bestpath no it is not computed;
// with -bestpath yes the FSG lattice gives 1 for every word, whatever -ascale); a likelihood
// ratio against a second, allphone decoder is meaningless because each decoder normalises its
// scores per frame by its own best active senone (-compallsen yes would fix that, at 2.5x the
// decoder's CPU time, for each of the two decoders).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "speech/grammar.hpp"

namespace kiosk::speech {

struct PhraseMatch {
  std::int32_t destination = -1;  // -1: no destination phrase in the words
  std::size_t first_word = 0;     // the phrase is words[first_word, first_word + word_count)
  std::size_t word_count = 0;
};

// The longest destination phrase found in `words` (phrases must come longest first, as
// build_grammar() orders them); the earliest one among equally long.
PhraseMatch match_destination(std::span<const DestinationPhrase> phrases, std::span<const std::string> words);

struct UtteranceEvidence {
  PhraseMatch match;
  std::int32_t speech_ms = 0;       // from the first to the last word
  std::int32_t destination_ms = 0;  // the destination phrase's words
  std::int32_t garbage_ms = 0;      // words of the garbage loop
};

struct RejectionThresholds {
  std::int32_t min_speech_ms = 200;
  std::int32_t min_destination_ms = 150;
  float max_garbage_share = 0.3f;  // garbage_ms / speech_ms; tuned with garbage_weight (README)
};

enum class Verdict { accepted, garbage, mostly_garbage, too_short, destination_too_short };

Verdict judge(const UtteranceEvidence& evidence, const RejectionThresholds& thresholds);

// How sure an accepted verdict is, 0..1: the part of the garbage allowance the utterance left
// unused (no garbage time: 1; garbage just under max_garbage_share: near 0). 0 when rejected.
// On the tune split, right selections averaged 5 % garbage, wrong ones and accepted
// out-of-grammar phrases 13-17 %: the share is what separates them.
float confidence(const UtteranceEvidence& evidence, const RejectionThresholds& thresholds, Verdict verdict);
std::string_view verdict_name(Verdict v);

}  // namespace kiosk::speech
