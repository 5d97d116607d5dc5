#include "speech/rejection.hpp"

#include <algorithm>

namespace kiosk::speech {

PhraseMatch match_destination(std::span<const DestinationPhrase> phrases, std::span<const std::string> words) {
  for (const DestinationPhrase& p : phrases) {
    if (p.words.empty() || p.words.size() > words.size()) continue;
    auto it = std::search(words.begin(), words.end(), p.words.begin(), p.words.end());
    if (it != words.end()) return {p.destination, std::size_t(it - words.begin()), p.words.size()};
  }
  return {};
}

Verdict judge(const UtteranceEvidence& e, const RejectionThresholds& t) {
  if (e.match.destination < 0) return Verdict::garbage;
  if (e.speech_ms < t.min_speech_ms) return Verdict::too_short;
  if (e.destination_ms < t.min_destination_ms) return Verdict::destination_too_short;
  if (float(e.garbage_ms) > t.max_garbage_share * float(e.speech_ms)) return Verdict::mostly_garbage;
  return Verdict::accepted;
}

float confidence(const UtteranceEvidence& e, const RejectionThresholds& t, Verdict v) {
  if (v != Verdict::accepted) return 0.0f;
  if (e.speech_ms <= 0 || t.max_garbage_share <= 0.0f) return 1.0f;
  const float share = float(e.garbage_ms) / float(e.speech_ms);
  return std::clamp(1.0f - share / t.max_garbage_share, 0.0f, 1.0f);
}

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::accepted:
      return "accepted";
    case Verdict::garbage:
      return "garbage";
    case Verdict::mostly_garbage:
      return "mostly_garbage";
    case Verdict::too_short:
      return "too_short";
    case Verdict::destination_too_short:
      return "destination_too_short";
  }
  return "?";
}

}  // namespace kiosk::speech
