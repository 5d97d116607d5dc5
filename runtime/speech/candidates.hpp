// Candidates, not a verdict: the destinations an utterance may have asked for, ranked, with
// how much doubt there is. Pure (unit-tested without a decoder).
//
// Evidence, from the one decode the recognizer already makes:
//   - the grammar's verdict (rejection.hpp) and its confidence (the garbage share);
//   - the destination slot's phones: the words after the carrier phrase, the destination's
//     own words as their pronunciations and the phone loop's words as their phones. When the
//     grammar's garbage beat a name (the commonest held-out loss, README), the loop still
//     spelled out what was said ("ph_jh ph_ih ph_m"), and aligning that to each destination's
//     pronunciation ranks the names it resembles.
// Decision: an accepted destination with confidence >= clear_confidence is one candidate
// (confirmed as before); otherwise the accepted one (if any) first, then every destination
// whose phones resemble the slot's by >= min_similarity and lie within `margin` of the best,
// at most three. Nothing resembles: no candidate (ask again). The firmware shows one
// candidate as "Library? yes / no" and several as a numbered list; none is ever acted on
// before the visitor confirms.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "speech/grammar.hpp"
#include "speech/rejection.hpp"

namespace kiosk::speech {

struct Candidate {
  std::int32_t destination = -1;
  float score = 0.0f;  // 0..1: the accepted one's confidence, or the phones' similarity
};

constexpr std::size_t kMaxCandidates = 3;

struct Candidates {
  std::array<Candidate, kMaxCandidates> items{};
  std::size_t count = 0;
  // 0..1: 1 - (best - second best score); an accepted, clear result: 1 - confidence. 1 when empty.
  float doubt = 1.0f;
  std::span<const Candidate> view() const { return {items.data(), count}; }
};

struct CandidateThresholds {
  float clear_confidence = 0.5f;    // an accepted destination this sure is the only candidate
  float min_similarity = 0.6f;      // phones of the slot against a destination's (phone_similarity)
  float margin = 0.2f;              // a candidate's similarity within this of the best
  std::size_t min_slot_phones = 3;  // fewer phones than this resemble too many names
};

// 1 - the weighted edit distance between two phone strings over the longer one's length
// (vowel for vowel 0.5, consonant for consonant 0.75, otherwise 1; an insertion or deletion 1).
float phone_similarity(std::span<const std::string> heard, std::span<const std::string> name);

// The destination slot's phones: the decoder's words after the last carrier/opener word,
// suffixes ("please") dropped; destination words as their pronunciations (from `grammar`),
// phone-loop words ("ph_aa") as their phone; empty when a word of neither kind ends it.
std::vector<std::string> slot_phones(const Grammar& grammar, std::span<const std::string> words);

Candidates rank_candidates(const Grammar& grammar, std::span<const std::string> words, Verdict verdict,
                           std::int32_t accepted_destination, float confidence, const CandidateThresholds& t);

}  // namespace kiosk::speech
