// Acoustic echo cancellation: the guide's own voice, played through the speaker and picked up
// again by the microphone, removed from the microphone signal so that listening can stay on
// while the guide speaks (barge-in). A thin owner of speexdsp's multi-delay block frequency-
// domain adaptive filter (SpeexEchoState) and, optionally (off by default), its residual echo suppressor (a
// SpeexPreprocessState with noise suppression and AGC turned off, so the recognizer sees
// the same spectrum as without the canceller). Nothing of speexdsp leaks out of this header.
//
// Both streams are 16-bit mono at the same rate, and sample i of the reference must be the
// sample the speaker played when the microphone captured sample i (the board aligns them; a
// fixed extra delay inside filter_ms is learnt by the filter). Allocates only in create().
// Not thread-safe: one thread (the speech worker's) calls process().
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "core/result.hpp"

namespace kiosk::audio {

struct EchoCancellerConfig {
  std::int32_t sample_rate = 16000;
  std::int32_t frame_samples = 160;  // 10 ms at 16 kHz: speexdsp works a frame at a time
  // The echo path's length the filter can model (delay + room reverberation). 128 ms covers a
  // speaker a few centimetres from the microphone plus a small room's early reflections.
  std::int32_t filter_ms = 128;
  // speexdsp's residual echo suppressor after the filter: off, because during double talk it
  // suppressed the visitor's voice too (tests/unit/audio: voice/error -2.7 dB with, +5.6 without).
  bool residual_suppression = false;
};

class EchoCanceller {
 public:
  // Errors name the bad setting (rate, frame size, filter length).
  static Result<std::unique_ptr<EchoCanceller>> create(const EchoCancellerConfig& config);
  ~EchoCanceller();
  EchoCanceller(const EchoCanceller&) = delete;
  EchoCanceller& operator=(const EchoCanceller&) = delete;

  // mic, reference and out are the same length, a multiple of frame_samples(); out may alias
  // mic. A reference of silence (the guide is quiet) passes the microphone through the filter
  // unchanged apart from what the filter has learnt. Returns an error for a bad length.
  Status process(std::span<const std::int16_t> mic, std::span<const std::int16_t> reference,
                 std::span<std::int16_t> out);
  // Forgets the echo path (a new speaker position, after an audio device was reopened).
  void reset();

  std::int32_t frame_samples() const { return config_.frame_samples; }
  const EchoCancellerConfig& config() const { return config_; }

 private:
  explicit EchoCanceller(const EchoCancellerConfig& config);
  struct Handles;
  EchoCancellerConfig config_;
  std::unique_ptr<Handles> h_;
};

}  // namespace kiosk::audio
