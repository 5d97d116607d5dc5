// runtime/core/wav: what is written reads back the same; other encodings are refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "core/file_io.hpp"
#include "core/wav.hpp"

namespace kiosk {
namespace {

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + std::to_string(::getpid()))).string();
}

TEST(Wav, WrittenFileReadsBackSampleForSample) {
  const std::vector<std::int16_t> samples{0, 1, -1, 32767, -32768, 1234};
  const std::string path = temp_path("wav_roundtrip.wav");
  ASSERT_TRUE(write_wav_atomic(path, 16000, 2, samples));
  auto wav = read_wav(path);
  ASSERT_TRUE(wav) << wav.error().message;
  EXPECT_EQ(wav->sample_rate, 16000);
  EXPECT_EQ(wav->channels, 2);
  EXPECT_EQ(wav->frames(), 3u);
  EXPECT_EQ(wav->samples, samples);
  std::filesystem::remove(path);
}

TEST(Wav, HeaderIsTheCanonical44Bytes) {
  const std::vector<std::int16_t> samples(10, 7);
  auto bytes = encode_wav(16000, 1, samples);
  EXPECT_EQ(bytes.size(), 44u + 20u);
}

TEST(Wav, EightBitFileIsRefusedNamingTheFile) {
  auto bytes = encode_wav(16000, 1, std::vector<std::int16_t>(4, 0));
  bytes[34] = std::byte{8};  // bits per sample
  auto wav = parse_wav(bytes, "clip.wav");
  ASSERT_FALSE(wav);
  EXPECT_EQ(wav.error().message, "clip.wav: fmt chunk: 8-bit samples (only 16-bit PCM is read)");
}

TEST(Wav, FloatFileIsRefused) {
  auto bytes = encode_wav(16000, 1, std::vector<std::int16_t>(4, 0));
  bytes[20] = std::byte{3};  // IEEE float
  auto wav = parse_wav(bytes, "f.wav");
  ASSERT_FALSE(wav);
  EXPECT_EQ(wav.error().message, "f.wav: fmt chunk: format 3 is not PCM");
}

TEST(Wav, NotRiffIsRefused) {
  const std::vector<std::byte> junk(50, std::byte{'x'});
  auto wav = parse_wav(junk, "junk.wav");
  ASSERT_FALSE(wav);
  EXPECT_EQ(wav.error().message, "junk.wav: not a RIFF/WAVE file");
}

TEST(Wav, MissingFileNamesThePath) {
  auto wav = read_wav("/nonexistent/x.wav");
  ASSERT_FALSE(wav);
  EXPECT_NE(wav.error().message.find("/nonexistent/x.wav"), std::string::npos);
}

}  // namespace
}  // namespace kiosk
