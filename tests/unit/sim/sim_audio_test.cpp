// SimAudioSource places each clip at its sample on the noise floor; SimAudioSink records what
// was played where it was played and writes a valid WAV.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/wav.hpp"
#include "hal/sim/sim_audio.hpp"

namespace kiosk::hal::sim {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("sim_audio_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

Scenario clip_scenario(const fs::path& wav, double at_s, float noise_dbfs) {
  Scenario s;
  s.noise_floor_dbfs = noise_dbfs;
  s.audio.push_back({at_s, wav, 0});
  return s;
}

TEST(SimAudioSource, ClipStartsAtItsSample) {
  TempDir dir;
  const fs::path wav = dir.path / "clip.wav";
  ASSERT_TRUE(write_wav_atomic(wav.string(), 16000, 1, std::vector<std::int16_t>(100, 10000)));
  auto source = SimAudioSource::create(clip_scenario(wav, 0.5, -140));
  ASSERT_TRUE(source) << source.error().message;
  std::vector<std::int16_t> out(16000);
  std::int64_t first_ns = -1;
  auto n = (*source)->read(1'000'000'000, 0, out, &first_ns);
  ASSERT_TRUE(n);
  ASSERT_EQ(*n, 16000u);  // one second of samples at 16 kHz
  EXPECT_EQ(first_ns, 0);
  EXPECT_EQ(out[7999], 0);
  EXPECT_EQ(out[8000], 10000);
  EXPECT_EQ(out[8099], 10000);
  EXPECT_EQ(out[8100], 0);
}

TEST(SimAudioSource, ReadsContinueWhereTheLastEnded) {
  auto source = SimAudioSource::create(Scenario{});
  ASSERT_TRUE(source);
  std::vector<std::int16_t> out(1000);
  std::int64_t first_ns = 0;
  EXPECT_EQ(*(*source)->read(10'000'000, 0, out, &first_ns), 160u);
  EXPECT_EQ(*(*source)->read(10'000'000, 0, out, &first_ns), 0u);
  EXPECT_EQ(*(*source)->read(20'000'000, 0, std::span(out).first(100), &first_ns), 100u);
  EXPECT_EQ(first_ns, 10'000'000);
  EXPECT_EQ(*(*source)->read(20'000'000, 0, out, &first_ns), 60u);
  EXPECT_EQ(first_ns, 10'000'000 + 100 * 62'500);
}

TEST(SimAudioSource, NoiseFloorHasItsLevel) {
  Scenario s;
  s.noise_floor_dbfs = -40;
  auto source = SimAudioSource::create(s);
  ASSERT_TRUE(source);
  double sum2 = 0;
  for (std::int64_t n = 0; n < 16000; ++n) sum2 += std::pow((*source)->sample_at(n), 2);
  const double rms_dbfs = 20 * std::log10(std::sqrt(sum2 / 16000) / 32768);
  EXPECT_NEAR(rms_dbfs, -40, 0.5);
}

TEST(SimAudioSource, StereoOr44kClipIsRefusedNamingTheFile) {
  TempDir dir;
  const fs::path wav = dir.path / "stereo.wav";
  ASSERT_TRUE(write_wav_atomic(wav.string(), 44100, 2, std::vector<std::int16_t>(100, 0)));
  auto source = SimAudioSource::create(clip_scenario(wav, 0, -60));
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().message, wav.string() + ": 44100 Hz, 2 channels: the sim microphone needs 16000 Hz mono");
}

TEST(SimAudioSink, RecordsAtStartTimeAndWritesAValidWav) {
  TempDir dir;
  SimAudioSink sink(22050);
  ASSERT_TRUE(sink.play(1'000'000'000, std::vector<std::int16_t>(10, 500)));
  ASSERT_TRUE(sink.play(1'000'000'000 + 5 * 1'000'000'000LL / 22050 + 1, std::vector<std::int16_t>(10, 100)));
  ASSERT_EQ(sink.samples().size(), 22050u + 15u);
  EXPECT_EQ(sink.samples()[22049], 0);
  EXPECT_EQ(sink.samples()[22050], 500);
  EXPECT_EQ(sink.samples()[22055], 600);  // overlapping plays mix
  EXPECT_EQ(sink.samples()[22064], 100);
  const std::string path = (dir.path / "voice.wav").string();
  ASSERT_TRUE(sink.save(path));
  auto wav = read_wav(path);
  ASSERT_TRUE(wav) << wav.error().message;
  EXPECT_EQ(wav->sample_rate, 22050);
  EXPECT_EQ(wav->channels, 1);
  EXPECT_EQ(wav->samples, std::vector<std::int16_t>(sink.samples().begin(), sink.samples().end()));
}

TEST(SimAudioSink, StopCutsWhatFollows) {
  SimAudioSink sink(16000);
  ASSERT_TRUE(sink.play(0, std::vector<std::int16_t>(16000, 1000)));
  sink.stop(500'000'000);
  EXPECT_EQ(sink.samples().size(), 8000u);
}

}  // namespace
}  // namespace kiosk::hal::sim
