// WAV files: 16-bit PCM (format 1, or WAVE_FORMAT_EXTENSIBLE with the PCM subformat), any rate
// and channel count, samples interleaved. Other encodings are refused with an error naming the
// file. Writing goes through write_file_atomic, so a reader never sees half a file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk {

struct WavData {
  int sample_rate = 0;  // Hz
  int channels = 0;
  std::vector<std::int16_t> samples;  // interleaved, frames * channels values
  std::size_t frames() const { return channels > 0 ? samples.size() / static_cast<std::size_t>(channels) : 0; }
};

// A chunk that says more bytes than the file holds (a truncated copy) is refused, except a data
// chunk whose size is 0xFFFFFFFF, which streaming writers leave to mean "to the end of the file".
// Files over kMaxWavFileBytes (about 35 min of 16 kHz stereo) are refused.
inline constexpr std::size_t kMaxWavFileBytes = std::size_t{256} << 20;
Result<WavData> read_wav(const std::string& path);
// The same from bytes already in memory; `name` is used in errors.
Result<WavData> parse_wav(std::span<const std::byte> bytes, const std::string& name);

// The whole file (44-byte header + samples, little-endian) as bytes.
std::vector<std::byte> encode_wav(int sample_rate, int channels, std::span<const std::int16_t> samples);
Status write_wav_atomic(const std::string& path, int sample_rate, int channels, std::span<const std::int16_t> samples);

}  // namespace kiosk
