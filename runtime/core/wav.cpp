#include "core/wav.hpp"

#include <cstring>

#include "core/file_io.hpp"

namespace kiosk {
namespace {

constexpr std::uint16_t kFormatPcm = 1;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;

std::uint32_t le32(const std::byte* p) {
  return std::to_integer<std::uint32_t>(p[0]) | std::to_integer<std::uint32_t>(p[1]) << 8 |
         std::to_integer<std::uint32_t>(p[2]) << 16 | std::to_integer<std::uint32_t>(p[3]) << 24;
}
std::uint16_t le16(const std::byte* p) {
  return static_cast<std::uint16_t>(std::to_integer<unsigned>(p[0]) | std::to_integer<unsigned>(p[1]) << 8);
}
bool tag_is(const std::byte* p, const char* tag) { return std::memcmp(p, tag, 4) == 0; }

constexpr std::size_t kSizeUnknown = 0xFFFFFFFFu;

// The chunk's four-character tag for messages, with bytes that are not printable as '?'.
std::string chunk_name(const std::byte* p) {
  std::string tag = "'";
  for (int i = 0; i < 4; ++i) {
    const auto c = std::to_integer<unsigned char>(p[i]);
    tag += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  return tag + "'";
}

struct Format {
  std::uint16_t tag = 0;
  int channels = 0;
  int rate = 0;
  int bits = 0;
  bool seen = false;
};

Status read_fmt(std::span<const std::byte> chunk, const std::string& name, Format& f) {
  if (chunk.size() < 16) return make_error(name + ": fmt chunk: shorter than 16 bytes");
  f.tag = le16(chunk.data());
  f.channels = le16(chunk.data() + 2);
  f.rate = static_cast<int>(le32(chunk.data() + 4) & 0x7fffffffu);
  f.bits = le16(chunk.data() + 14);
  if (f.tag == kFormatExtensible && chunk.size() >= 26) f.tag = le16(chunk.data() + 24);
  if (f.tag != kFormatPcm) return make_error(name + ": fmt chunk: format " + std::to_string(f.tag) + " is not PCM");
  if (f.bits != 16)
    return make_error(name + ": fmt chunk: " + std::to_string(f.bits) + "-bit samples (only 16-bit PCM is read)");
  if (f.channels < 1 || f.rate < 1) return make_error(name + ": fmt chunk: no channels or zero rate");
  f.seen = true;
  return {};
}

void put32(std::vector<std::byte>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xff));
}
void put16(std::vector<std::byte>& out, std::uint16_t v) {
  out.push_back(static_cast<std::byte>(v & 0xff));
  out.push_back(static_cast<std::byte>(v >> 8));
}
void put_tag(std::vector<std::byte>& out, const char* tag) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::byte>(tag[i]));
}

}  // namespace

Result<WavData> parse_wav(std::span<const std::byte> bytes, const std::string& name) {
  if (bytes.size() < 12 || !tag_is(bytes.data(), "RIFF") || !tag_is(bytes.data() + 8, "WAVE"))
    return make_error(name + ": not a RIFF/WAVE file");
  Format f;
  std::size_t at = 12;
  while (at + 8 <= bytes.size()) {
    const std::byte* head = bytes.data() + at;
    const std::size_t size = le32(head + 4);
    const std::size_t body = at + 8;
    // A streaming writer that cannot seek back leaves the data size at 0xFFFFFFFF: "to the end".
    const bool open_ended = tag_is(head, "data") && size == kSizeUnknown;
    if (size > bytes.size() - body && !open_ended)
      return make_error(name + ": " + chunk_name(head) + " chunk at byte " + std::to_string(at) + " says " +
                        std::to_string(size) + " bytes but the file holds " + std::to_string(bytes.size() - body) +
                        " after its header (truncated)");
    const std::size_t avail = std::min(size, bytes.size() - body);
    if (tag_is(head, "fmt ")) {
      if (Status s = read_fmt(bytes.subspan(body, avail), name, f); !s) return s.error();
    } else if (tag_is(head, "data")) {
      if (!f.seen) return make_error(name + ": data chunk before the fmt chunk");
      WavData wav{f.rate, f.channels, {}};
      const std::size_t frame_bytes = 2 * static_cast<std::size_t>(f.channels);
      if (avail % frame_bytes != 0)
        return make_error(name + ": data chunk: " + std::to_string(avail) + " bytes is not a whole number of " +
                          std::to_string(frame_bytes) + "-byte frames (truncated)");
      wav.samples.resize(avail / frame_bytes * static_cast<std::size_t>(f.channels));
      for (std::size_t i = 0; i < wav.samples.size(); ++i)
        wav.samples[i] = static_cast<std::int16_t>(le16(bytes.data() + body + 2 * i));
      return wav;
    }
    at = body + avail + (avail & 1);  // chunks are padded to even sizes
  }
  return make_error(name + (f.seen ? ": no data chunk" : ": no fmt chunk"));
}

Result<WavData> read_wav(const std::string& path) {
  auto bytes = read_file_bytes(path, kMaxWavFileBytes);
  if (!bytes) return bytes.error();
  return parse_wav(*bytes, path);
}

std::vector<std::byte> encode_wav(int sample_rate, int channels, std::span<const std::int16_t> samples) {
  const auto data_bytes = static_cast<std::uint32_t>(samples.size() * 2);
  const auto block = static_cast<std::uint16_t>(2 * channels);
  std::vector<std::byte> out;
  out.reserve(44 + data_bytes);
  put_tag(out, "RIFF");
  put32(out, 36 + data_bytes);
  put_tag(out, "WAVE");
  put_tag(out, "fmt ");
  put32(out, 16);
  put16(out, kFormatPcm);
  put16(out, static_cast<std::uint16_t>(channels));
  put32(out, static_cast<std::uint32_t>(sample_rate));
  put32(out, static_cast<std::uint32_t>(sample_rate) * block);
  put16(out, block);
  put16(out, 16);
  put_tag(out, "data");
  put32(out, data_bytes);
  for (std::int16_t s : samples) put16(out, static_cast<std::uint16_t>(s));
  return out;
}

Status write_wav_atomic(const std::string& path, int sample_rate, int channels, std::span<const std::int16_t> samples) {
  if (sample_rate < 1 || channels < 1)
    return make_error(path + ": cannot write a WAV with rate " + std::to_string(sample_rate) + " and " +
                      std::to_string(channels) + " channels");
  return write_file_atomic(path, encode_wav(sample_rate, channels, samples));
}

}  // namespace kiosk
