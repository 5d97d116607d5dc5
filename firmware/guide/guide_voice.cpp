#include "firmware/guide/guide_voice.hpp"

#include <algorithm>
#include <cstdio>

namespace kiosk::firmware {

GuideVoice::GuideVoice(const Content& content) : content_(&content), sets_(content.routes.size()) {}

GuideVoice::~GuideVoice() {
  if (worker_.joinable()) worker_.join();
}

void GuideVoice::start_synthesis(voice::VoiceSettings settings) {
  worker_ = std::thread([this, settings] {
    struct Settle {
      std::atomic<bool>& flag;
      ~Settle() { flag.store(true, std::memory_order_release); }
    } settle{settled_};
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

void GuideVoice::begin_route() {
  sentence_ = nullptr;
  queued_leg_ = sentence_leg_ = -1;
}

void GuideVoice::stop(hal::AudioSink* sink, std::int64_t now_ns) {
  if (sink && sentence_) sink->stop(now_ns);
  sentence_ = nullptr;
  queued_leg_ = sentence_leg_ = -1;
  voice_free_ns_ = now_ns;
}

void GuideVoice::update(const planner::TickOutput& out, int destination, bool explaining, hal::AudioSink* sink,
                        std::int64_t now_ns) {
  if (!explaining || !ready() || destination < 0 || out.leg <= queued_leg_) return;
  const auto& utterances = sets_[static_cast<std::size_t>(destination)].utterances;
  if (out.leg >= static_cast<int>(utterances.size())) return;
  queued_leg_ = out.leg;
  sentence_leg_ = out.leg;
  sentence_start_ns_ = std::max(now_ns, voice_free_ns_);
  sentence_ = &utterances[static_cast<std::size_t>(out.leg)];
  voice_free_ns_ = sentence_start_ns_ + static_cast<std::int64_t>(sentence_->duration_s() * 1e9);
  if (sink) (void)sink->play(sentence_start_ns_, sentence_->samples);
  ++sentences_spoken_;
}

float GuideVoice::mouth_open(std::int64_t now_ns) const {
  const voice::Utterance* u = sentence_;
  return u ? voice::mouth_openness(*u, static_cast<double>(now_ns - sentence_start_ns_) * 1e-9) : 0.0f;
}

std::string_view GuideVoice::subtitle(std::int64_t now_ns) const {
  const voice::Utterance* u = sentence_;
  return u ? voice::spoken_prefix(*u, static_cast<double>(now_ns - sentence_start_ns_) * 1e-9) : std::string_view{};
}

}  // namespace kiosk::firmware
