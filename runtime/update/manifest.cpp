#include "update/manifest.hpp"

#include <charconv>

namespace kiosk::update {
namespace {

constexpr std::uint64_t kMaxBlobBytes = std::uint64_t{1} << 40;  // 1 TiB: keeps sums far from overflow

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t pos = 0;
  while (pos <= line.size()) {
    const std::size_t end = std::min(line.find(' ', pos), line.size());
    words.push_back(line.substr(pos, end - pos));
    pos = end + 1;
  }
  return words;
}

bool parse_u64(std::string_view text, std::uint64_t& out) {
  if (text.empty() || text.size() > 19 || (text.size() > 1 && text[0] == '0')) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc{} && ptr == text.data() + text.size();
}

bool parse_hex(std::string_view text, Hash& out) {
  if (text.size() != 2 * out.size()) return false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    unsigned v = 0;
    auto [ptr, ec] = std::from_chars(text.data() + 2 * i, text.data() + 2 * i + 2, v, 16);
    if (ec != std::errc{} || ptr != text.data() + 2 * i + 2) return false;
    out[i] = static_cast<std::uint8_t>(v);
  }
  for (char c : text)
    if (c >= 'A' && c <= 'F') return false;  // one spelling only: lower case
  return true;
}

bool parse_kind(std::string_view text, BlobKind& out) {
  for (BlobKind k : {BlobKind::motion, BlobKind::map, BlobKind::poster})
    if (text == blob_kind_name(k)) {
      out = k;
      return true;
    }
  return false;
}

// "2026-12-21T13:40:00Z": digits where digits go, the separators fixed.
bool plausible_utc_time(std::string_view t) {
  constexpr std::string_view shape = "dddd-dd-ddTdd:dd:ddZ";
  if (t.size() != shape.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (shape[i] == 'd' ? !(t[i] >= '0' && t[i] <= '9') : t[i] != shape[i]) return false;
  return true;
}

class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) return false;  // every line ends with '\n'
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  bool at_end() const { return pos_ == text_.size(); }
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

}  // namespace

const char* blob_kind_name(BlobKind kind) {
  switch (kind) {
    case BlobKind::motion:
      return "motion";
    case BlobKind::map:
      return "map";
    case BlobKind::poster:
      return "poster";
  }
  return "?";
}

const char* blob_file_name(BlobKind kind) {
  switch (kind) {
    case BlobKind::motion:
      return "motion.blob";
    case BlobKind::map:
      return "map.blob";
    case BlobKind::poster:
      return "poster.png";
  }
  return "?";
}

const ManifestBlob* Manifest::find(BlobKind kind) const {
  for (const ManifestBlob& b : blobs)
    if (b.kind == kind) return &b;
  return nullptr;
}

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[bytes[i] >> 4];
    s += digits[bytes[i] & 15];
  }
  return s;
}

std::string format_manifest(const Manifest& m) {
  std::string s = "kiosk-content-bundle 1\n";
  s += "content-version " + std::to_string(m.content_version) + "\n";
  s += "min-firmware " + m.min_firmware.text() + "\n";
  s += "created " + m.created + "\n";
  s += std::string("rollback ") + (m.rollback ? "yes" : "no") + "\n";
  for (const ManifestBlob& b : m.blobs)
    s += std::string("blob ") + blob_kind_name(b.kind) + " " + std::to_string(b.offset) + " " + std::to_string(b.size) +
         " blake2b-256 " + hex(b.hash.data(), b.hash.size()) + "\n";
  return s;
}

Result<Manifest> parse_manifest(std::string_view text, std::uint64_t payload_offset, const std::string& name) {
  LineReader lines(text);
  std::string_view line;
  const auto fail = [&](const std::string& what) {
    return make_error(name + ": manifest line " + std::to_string(lines.number()) + ": " + what);
  };
  // key value: the fixed header lines, in order.
  const auto value_of = [&](std::string_view key, std::string_view& value) -> bool {
    if (!lines.next(line)) return false;
    if (line.substr(0, key.size()) != key || line.size() <= key.size() || line[key.size()] != ' ') return false;
    value = line.substr(key.size() + 1);
    return true;
  };
  Manifest m;
  std::string_view v;
  if (!value_of("kiosk-content-bundle", v) || v != "1") return fail("expected \"kiosk-content-bundle 1\"");
  if (!value_of("content-version", v) || !parse_u64(v, m.content_version) || m.content_version == 0)
    return fail("expected \"content-version N\" with N >= 1");
  if (!value_of("min-firmware", v)) return fail("expected \"min-firmware V\"");
  auto fw = parse_firmware_version(v);
  if (!fw) return fail(fw.error().message);
  m.min_firmware = *fw;
  if (!value_of("created", v) || !plausible_utc_time(v)) return fail("expected \"created YYYY-MM-DDTHH:MM:SSZ\"");
  m.created = std::string(v);
  if (!value_of("rollback", v) || (v != "yes" && v != "no")) return fail("expected \"rollback yes|no\"");
  m.rollback = v == "yes";
  std::uint64_t next_offset = payload_offset;
  while (lines.next(line)) {
    const auto w = split_words(line);
    ManifestBlob b;
    if (w.size() != 6 || w[0] != "blob" || w[4] != "blake2b-256")
      return fail("expected \"blob KIND OFFSET SIZE blake2b-256 HEX\"");
    if (!parse_kind(w[1], b.kind)) return fail("unknown blob kind \"" + std::string(w[1]) + "\"");
    if (m.find(b.kind)) return fail("a second " + std::string(w[1]) + " blob");
    if (!parse_u64(w[2], b.offset) || !parse_u64(w[3], b.size) || b.size == 0 || b.size > kMaxBlobBytes)
      return fail("bad offset or size");
    if (b.offset != next_offset) return fail("blob does not start at " + std::to_string(next_offset));
    if (!parse_hex(w[5], b.hash)) return fail("hash is not 64 lower-case hex digits");
    next_offset = align_up(b.offset + b.size, kBlobAlignment);
    m.blobs.push_back(b);
  }
  if (!lines.at_end()) return fail("the last line has no newline");
  if (!m.find(BlobKind::motion) || !m.find(BlobKind::map)) return fail("a bundle needs a motion and a map blob");
  return m;
}

}  // namespace kiosk::update
