#include "guide_voice.hpp"

#include <algorithm>
#include <cstdio>

namespace kiosk::firmware {

GuideVoice::GuideVoice(const Content& content) : content_(&content), sets_(content.routes.size()) {}

GuideVoice::~GuideVoice() {
  if (worker_.joinable()) worker_.join();
}

void GuideVoice::start_synthesis(voice::VoiceSettings settings) {
  worker_ = std::thread([this, settings] {
    auto synth = voice::VoiceSynth::create(settings);
    if (!synth) {
      std::fprintf(stderr, "guide-appliance: voice: %s (the guide explains silently)\n", synth.error().message.c_str());
      return;
    }
    for (std::size_t d = 0; d < content_->routes.size(); ++d) {
      auto set = synth->synthesise_legs(content_->routes[d].legs);
      if (!set) {
        std::fprintf(stderr, "guide-appliance: voice: %s (the guide explains silently)\n", set.error().message.c_str());
        return;
      }
      sets_[d] = std::move(*set);
    }
    ready_.store(true, std::memory_order_release);
  });
}

void GuideVoice::begin_route(int destination) {
  destination_ = destination;
  queued_leg_ = sentence_leg_ = -1;
}

void GuideVoice::stop(hal::AudioSink* sink, std::int64_t now_ns) {
  if (sink && destination_ >= 0) sink->stop(now_ns);
  destination_ = -1;
  queued_leg_ = sentence_leg_ = -1;
  voice_free_ns_ = now_ns;
}

const voice::Utterance* GuideVoice::sentence() const {
  if (!ready() || destination_ < 0 || sentence_leg_ < 0) return nullptr;
  const auto& utterances = sets_[static_cast<std::size_t>(destination_)].utterances;
  return sentence_leg_ < static_cast<int>(utterances.size()) ? &utterances[static_cast<std::size_t>(sentence_leg_)] : nullptr;
}

void GuideVoice::update(const planner::TickOutput& out, bool explaining, hal::AudioSink* sink, std::int64_t now_ns) {
  if (!explaining || !ready() || destination_ < 0 || out.leg <= queued_leg_) return;
  const auto& utterances = sets_[static_cast<std::size_t>(destination_)].utterances;
  if (out.leg >= static_cast<int>(utterances.size())) return;
  queued_leg_ = out.leg;
  sentence_leg_ = out.leg;
  sentence_start_ns_ = std::max(now_ns, voice_free_ns_);
  const voice::Utterance& u = utterances[static_cast<std::size_t>(out.leg)];
  voice_free_ns_ = sentence_start_ns_ + static_cast<std::int64_t>(u.duration_s() * 1e9);
  if (sink) (void)sink->play(sentence_start_ns_, u.samples);
  ++sentences_spoken_;
}

float GuideVoice::mouth_open(std::int64_t now_ns) const {
  const voice::Utterance* u = sentence();
  return u ? voice::mouth_openness(*u, static_cast<double>(now_ns - sentence_start_ns_) * 1e-9) : 0.0f;
}

std::string_view GuideVoice::subtitle(std::int64_t now_ns) const {
  const voice::Utterance* u = sentence();
  return u ? voice::spoken_prefix(*u, static_cast<double>(now_ns - sentence_start_ns_) * 1e-9) : std::string_view{};
}

}  // namespace kiosk::firmware
