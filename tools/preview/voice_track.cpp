#include "voice_track.hpp"

#include <algorithm>

namespace kiosk::preview {
namespace {

constexpr double kGap_s = 0.2;         // between one sentence and the next, at the least
constexpr double kSubtitleHold_s = 1;  // the last subtitle stays up this long after it is said

}  // namespace

VoiceTrack::VoiceTrack(const voice::UtteranceSet& set, std::span<const map::Leg> legs, const PlayedVariant& played,
                       float fps)
    : set_(&set), legs_(legs) {
  int last_leg = -1;
  double free_s = 0;  // when the voice is free again
  const int sentences = static_cast<int>(set.utterances.size());
  for (std::size_t i = 0; i < played.ticks.size(); ++i) {
    const PlayedTick& t = played.ticks[i];
    if (!t.explaining || t.leg == last_leg || t.leg < 0 || t.leg >= sentences) continue;
    last_leg = t.leg;
    const double leg_start_s = static_cast<double>(i) / fps;
    const double start_s = std::max(leg_start_s, free_s);
    placed_.push_back({t.leg, start_s, leg_start_s});
    free_s = start_s + set.utterances[t.leg].duration_s() + kGap_s;
  }
}

VoiceMoment VoiceTrack::at(double t_s, bool explaining) const {
  const auto after = std::upper_bound(placed_.begin(), placed_.end(), t_s,
                                      [](double t, const PlacedSentence& p) { return t < p.start_s; });
  if (after == placed_.begin()) return {};
  const PlacedSentence& p = *(after - 1);
  const voice::Utterance& u = set_->utterances[p.leg];
  const double local_s = t_s - p.start_s;
  const bool last = after == placed_.end();
  if (last && !explaining && local_s > u.duration_s() + kSubtitleHold_s) return {};
  return {p.leg, voice::mouth_openness(u, local_s), voice::spoken_prefix(u, local_s), legs_[p.leg].text_ja};
}

double VoiceTrack::end_s() const {
  if (placed_.empty()) return 0;
  return placed_.back().start_s + set_->utterances[placed_.back().leg].duration_s();
}

int VoiceTrack::rate_hz() const { return set_->utterances.empty() ? 22050 : set_->utterances.front().rate_hz; }

std::vector<std::int16_t> VoiceTrack::mix(double duration_s) const {
  const int rate = rate_hz();
  std::vector<std::int16_t> out(static_cast<std::size_t>(std::max(0.0, duration_s) * rate), 0);
  for (const PlacedSentence& p : placed_) {
    const voice::Utterance& u = set_->utterances[p.leg];
    const auto first = static_cast<std::size_t>(p.start_s * rate);
    for (std::size_t i = 0; i < u.samples.size() && first + i < out.size(); ++i) out[first + i] = u.samples[i];
  }
  return out;
}

}  // namespace kiosk::preview
