#include "audio/echo_canceller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "echo_path.hpp"

namespace kiosk::audio {
namespace {

using namespace testing;

constexpr std::size_t kRate = 16000;

double db(double ratio) { return 10.0 * std::log10(ratio); }

// Runs the canceller over mic/reference in 10 ms chunks, as the speech worker would.
std::vector<std::int16_t> cancel(EchoCanceller& aec, std::span<const std::int16_t> mic,
                                 std::span<const std::int16_t> reference) {
  std::vector<std::int16_t> out(mic.size());
  const std::size_t n = std::size_t(aec.frame_samples());
  for (std::size_t at = 0; at + n <= mic.size(); at += n)
    EXPECT_TRUE(aec.process(mic.subspan(at, n), reference.subspan(at, n), std::span(out).subspan(at, n)).ok());
  return out;
}

TEST(EchoCanceller, RefusesBadSettings) {
  EchoCancellerConfig c;
  c.frame_samples = 7;
  auto a = EchoCanceller::create(c);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("frame_samples 7"), std::string::npos);
  c = {};
  c.filter_ms = 0;
  EXPECT_FALSE(EchoCanceller::create(c).ok());
  c = {};
  c.sample_rate = 1000;
  EXPECT_FALSE(EchoCanceller::create(c).ok());
}

TEST(EchoCanceller, RefusesMismatchedLengths) {
  auto aec = EchoCanceller::create({});
  ASSERT_TRUE(aec.ok());
  std::vector<std::int16_t> a(160), b(320), out(160);
  EXPECT_FALSE((*aec)->process(a, b, out).ok());
  std::vector<std::int16_t> odd(100);
  EXPECT_FALSE((*aec)->process(odd, odd, odd).ok());
}

// ERLE: the echo's energy over what is left of it, after the filter has converged (the last
// 3 of 8 s; the microphone's noise floor and the speaker's soft clipping bound it): 36 dB
// measured, with or without the residual suppressor.
TEST(EchoCanceller, AttenuatesASyntheticEchoPath) {
  const auto played = speech_like(8 * kRate, 1);
  const auto mic = to_pcm(echo_of(played, EchoPath{}));
  for (bool residual : {false, true}) {
    EchoCancellerConfig c;
    c.residual_suppression = residual;
    auto aec = EchoCanceller::create(c);
    ASSERT_TRUE(aec.ok());
    const auto out = cancel(**aec, mic, played);
    const double erle = db(energy(std::span<const std::int16_t>(mic), 5 * kRate) /
                           energy(std::span<const std::int16_t>(out), 5 * kRate));
    std::printf("residual suppression %s: ERLE %.1f dB\n", residual ? "on" : "off", erle);
    EXPECT_GT(erle, 25.0);
  }
}

// Double talk: a visitor speaks while the guide does. Their voice must come through: the
// output's difference from the near-end voice is well below the voice itself.
// (speexdsp's residual echo suppressor, measured here: -2.7 dB, it eats the visitor's voice
// while the guide talks; without it +5.6 dB from -11.5: hence off by default.)
TEST(EchoCanceller, KeepsTheVisitorsVoiceDuringDoubleTalk) {
  auto aec = EchoCanceller::create({});
  ASSERT_TRUE(aec.ok());
  const auto played = speech_like(8 * kRate, 2);
  const auto echo = echo_of(played, EchoPath{});
  const auto visitor = speech_like(8 * kRate, 3, 4000);
  std::vector<double> mic_d(echo.size());
  for (std::size_t i = 0; i < mic_d.size(); ++i) mic_d[i] = echo[i] + (i >= 5 * kRate ? visitor[i] : 0);
  const auto mic = to_pcm(mic_d);
  const auto out = cancel(**aec, mic, played);
  std::vector<double> error(out.size());
  double voice = 0, err = 0, echo_e = 0;
  for (std::size_t i = 5 * kRate + kRate / 2; i < out.size(); ++i) {
    voice += double(visitor[i]) * visitor[i];
    err += (double(out[i]) - visitor[i]) * (double(out[i]) - visitor[i]);
    echo_e += echo[i] * echo[i];
  }
  const double voice_to_echo_in = db(voice / echo_e), voice_to_error_out = db(voice / err);
  std::printf("double talk: voice/echo in %.1f dB, voice/(out - voice) %.1f dB\n", voice_to_echo_in,
              voice_to_error_out);
  EXPECT_GT(voice_to_error_out, voice_to_echo_in + 12.0);
}

// With a silent reference (the guide quiet) the visitor's voice passes almost untouched.
TEST(EchoCanceller, PassesTheMicrophoneWhenTheGuideIsQuiet) {
  auto aec = EchoCanceller::create({});
  ASSERT_TRUE(aec.ok());
  const auto visitor = speech_like(3 * kRate, 4, 4000);
  const std::vector<std::int16_t> silence(visitor.size(), 0);
  const auto out = cancel(**aec, visitor, silence);
  const double kept =
      energy(std::span<const std::int16_t>(out), kRate) / energy(std::span<const std::int16_t>(visitor), kRate);
  EXPECT_GT(kept, 0.7);
  EXPECT_LT(kept, 1.3);
}

}  // namespace
}  // namespace kiosk::audio
