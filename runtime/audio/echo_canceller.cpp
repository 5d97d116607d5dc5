#include "audio/echo_canceller.hpp"

#include <speex/speex_echo.h>
#include <speex/speex_preprocess.h>

#include <algorithm>
#include <string>
#include <vector>

namespace kiosk::audio {

struct EchoCanceller::Handles {
  SpeexEchoState* echo = nullptr;
  SpeexPreprocessState* residual = nullptr;
  std::vector<std::int16_t> frame_out;  // speexdsp must not write into its own input
  ~Handles() {
    if (residual) speex_preprocess_state_destroy(residual);
    if (echo) speex_echo_state_destroy(echo);
  }
};

EchoCanceller::EchoCanceller(const EchoCancellerConfig& config) : config_(config), h_(std::make_unique<Handles>()) {}
EchoCanceller::~EchoCanceller() = default;

namespace {

Status check(const EchoCancellerConfig& c) {
  if (c.sample_rate < 8000 || c.sample_rate > 48000)
    return Error{"echo canceller: sample_rate " + std::to_string(c.sample_rate) + " outside 8000..48000"};
  // speexdsp's FFT wants frames of 2^a 3^b 5^c samples; 10-20 ms is what it is tuned for.
  if (c.frame_samples < c.sample_rate / 200 || c.frame_samples > c.sample_rate / 25)
    return Error{"echo canceller: frame_samples " + std::to_string(c.frame_samples) + " is not 5..40 ms"};
  if (c.filter_ms < 10 || c.filter_ms > 1000)
    return Error{"echo canceller: filter_ms " + std::to_string(c.filter_ms) + " outside 10..1000"};
  return {};
}

void turn_off(SpeexPreprocessState* st, int request) {
  int off = 0;
  speex_preprocess_ctl(st, request, &off);
}

}  // namespace

Result<std::unique_ptr<EchoCanceller>> EchoCanceller::create(const EchoCancellerConfig& config) {
  if (auto s = check(config); !s) return s.error();
  std::unique_ptr<EchoCanceller> aec(new EchoCanceller(config));
  const int filter_samples = config.filter_ms * config.sample_rate / 1000;
  aec->h_->echo = speex_echo_state_init(config.frame_samples, filter_samples);
  if (!aec->h_->echo) return Error{"echo canceller: speex_echo_state_init failed"};
  int rate = config.sample_rate;
  speex_echo_ctl(aec->h_->echo, SPEEX_ECHO_SET_SAMPLING_RATE, &rate);
  if (config.residual_suppression) {
    aec->h_->residual = speex_preprocess_state_init(config.frame_samples, config.sample_rate);
    if (!aec->h_->residual) return Error{"echo canceller: speex_preprocess_state_init failed"};
    turn_off(aec->h_->residual, SPEEX_PREPROCESS_SET_DENOISE);  // the recognizer has its own front end
    turn_off(aec->h_->residual, SPEEX_PREPROCESS_SET_AGC);
    turn_off(aec->h_->residual, SPEEX_PREPROCESS_SET_DEREVERB);
    speex_preprocess_ctl(aec->h_->residual, SPEEX_PREPROCESS_SET_ECHO_STATE, aec->h_->echo);
  }
  aec->h_->frame_out.resize(std::size_t(config.frame_samples));
  return aec;
}

Status EchoCanceller::process(std::span<const std::int16_t> mic, std::span<const std::int16_t> reference,
                              std::span<std::int16_t> out) {
  const std::size_t n = std::size_t(config_.frame_samples);
  if (mic.size() != reference.size() || mic.size() != out.size() || mic.size() % n != 0)
    return Error{"echo canceller: mic " + std::to_string(mic.size()) + ", reference " +
                 std::to_string(reference.size()) + " and out " + std::to_string(out.size()) +
                 " samples must be equal multiples of " + std::to_string(n)};
  std::int16_t* frame = h_->frame_out.data();
  for (std::size_t at = 0; at < mic.size(); at += n) {
    speex_echo_cancellation(h_->echo, mic.data() + at, reference.data() + at, frame);
    if (h_->residual) speex_preprocess_run(h_->residual, frame);
    std::copy(frame, frame + n, out.begin() + std::ptrdiff_t(at));
  }
  return {};
}

void EchoCanceller::reset() { speex_echo_state_reset(h_->echo); }

}  // namespace kiosk::audio
