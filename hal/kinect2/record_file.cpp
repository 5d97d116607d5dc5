#include "hal/kinect2/record_file.hpp"

#include <unistd.h>
#include <xxhash.h>

#include <cstring>

#include "core/file_io.hpp"
#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2 {

namespace {

constexpr char kMagic[8] = {'K', '2', 'R', 'E', 'C', 'O', 'R', 'D'};
constexpr std::size_t kHeaderBytes = 32;
constexpr std::size_t kTableEntryBytes = 32;
constexpr std::size_t kMaxSections = 16;
constexpr std::size_t kPacketHeaderBytes = 16;
constexpr std::size_t kWrittenSections = 6;
constexpr std::size_t kMaxPacketBytes = 98304;

std::uint64_t load_u64(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint64_t>(load_u32(b, at)) | static_cast<std::uint64_t>(load_u32(b, at + 4)) << 32;
}
void store_u64(std::span<std::uint8_t> b, std::size_t at, std::uint64_t v) {
  store_u32(b, at, static_cast<std::uint32_t>(v));
  store_u32(b, at + 4, static_cast<std::uint32_t>(v >> 32));
}

std::string info_text(const std::map<std::string, std::string>& info) {
  std::string text;
  for (const auto& [k, v] : info) text += k + "=" + v + "\n";
  return text;
}

std::map<std::string, std::string> parse_info(std::span<const std::uint8_t> bytes) {
  std::map<std::string, std::string> info;
  std::string line;
  for (std::uint8_t c : bytes) {
    if (c != '\n') {
      line.push_back(static_cast<char>(c));
      continue;
    }
    const auto eq = line.find('=');
    if (eq != std::string::npos) info[line.substr(0, eq)] = line.substr(eq + 1);
    line.clear();
  }
  return info;
}

}  // namespace

PacketView Recording::packet(std::size_t index) const {
  const std::span<const std::uint8_t> all(packets);
  const std::size_t at = packet_offsets[index];
  PacketView v;
  const std::uint32_t length = load_u32(all, at);
  v.status_ok = load_u16(all, at + 4) == 0;
  v.host_time_ns = static_cast<std::int64_t>(load_u64(all, at + 8));
  v.data = all.subspan(at + kPacketHeaderBytes, length);
  return v;
}

Result<RecordWriter> RecordWriter::create(const std::string& path, const std::map<std::string, std::string>& info,
                                          const RecordedResponses& responses) {
  RecordWriter w;
  w.path_ = path;
  w.tmp_path_ = path + ".tmp";
  w.file_ = std::fopen(w.tmp_path_.c_str(), "wb");
  if (!w.file_) return make_error(w.tmp_path_ + ": cannot create (" + std::strerror(errno) + ")");
  std::vector<std::uint8_t> zeros(kHeaderBytes + kWrittenSections * kTableEntryBytes, 0);
  if (auto s = w.write_bytes(zeros); !s) return s.error();
  const std::string text = info_text(info);
  const std::pair<const char*, std::span<const std::uint8_t>> parts[] = {
      {"INFO", {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}},
      {"FWVR", responses.firmware},
      {"SERL", responses.serial_page},
      {"PRMS", responses.depth_params},
      {"P0TB", responses.p0_page}};
  for (const auto& [tag, bytes] : parts) {
    Section s;
    std::memcpy(s.tag, tag, 4);
    s.offset = w.offset_;
    s.size = bytes.size();
    s.hash = XXH3_64bits(bytes.data(), bytes.size());
    if (auto st = w.write_bytes(bytes); !st) return st.error();
    w.sections_.push_back(s);
  }
  Section pkts;
  std::memcpy(pkts.tag, "PKTS", 4);
  pkts.offset = w.offset_;
  w.sections_.push_back(pkts);
  auto* state = XXH3_createState();
  XXH3_64bits_reset(state);
  w.pkts_state_ = state;
  return w;
}

RecordWriter::RecordWriter(RecordWriter&& o) noexcept
    : path_(std::move(o.path_)),
      tmp_path_(std::move(o.tmp_path_)),
      file_(o.file_),
      sections_(std::move(o.sections_)),
      pkts_state_(o.pkts_state_),
      offset_(o.offset_),
      packets_(o.packets_) {
  o.file_ = nullptr;
  o.pkts_state_ = nullptr;
}

RecordWriter::~RecordWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_path_.c_str());  // unfinished: never replaces anything
  }
  if (pkts_state_) XXH3_freeState(static_cast<XXH3_state_t*>(pkts_state_));
}

Status RecordWriter::write_bytes(std::span<const std::uint8_t> bytes) {
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    return make_error(tmp_path_ + ": write failed (" + std::strerror(errno) + ")");
  offset_ += bytes.size();
  return {};
}

Status RecordWriter::append_packet(std::int64_t host_time_ns, bool status_ok, std::span<const std::uint8_t> data) {
  std::array<std::uint8_t, kPacketHeaderBytes> h{};
  store_u32(h, 0, static_cast<std::uint32_t>(data.size()));
  store_u16(h, 4, status_ok ? 0 : 1);
  store_u64(h, 8, static_cast<std::uint64_t>(host_time_ns));
  auto* state = static_cast<XXH3_state_t*>(pkts_state_);
  XXH3_64bits_update(state, h.data(), h.size());
  XXH3_64bits_update(state, data.data(), data.size());
  if (auto s = write_bytes(h); !s) return s;
  if (auto s = write_bytes(data); !s) return s;
  ++packets_;
  return {};
}

Status RecordWriter::finish() {
  Section& pkts = sections_.back();
  pkts.size = offset_ - pkts.offset;
  pkts.hash = XXH3_64bits_digest(static_cast<XXH3_state_t*>(pkts_state_));
  std::vector<std::uint8_t> head(kHeaderBytes + sections_.size() * kTableEntryBytes, 0);
  std::span<std::uint8_t> h(head);
  std::memcpy(head.data(), kMagic, 8);
  store_u16(h, 8, kRecordFormatMajor);
  store_u16(h, 10, kRecordFormatMinor);
  store_u32(h, 12, static_cast<std::uint32_t>(sections_.size()));
  store_u64(h, 16, offset_);
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    const std::size_t at = kHeaderBytes + i * kTableEntryBytes;
    std::memcpy(head.data() + at, sections_[i].tag, 4);
    store_u64(h, at + 8, sections_[i].offset);
    store_u64(h, at + 16, sections_[i].size);
    store_u64(h, at + 24, sections_[i].hash);
  }
  store_u64(h, 24, XXH3_64bits(head.data(), head.size()));
  if (std::fseek(file_, 0, SEEK_SET) != 0 || std::fwrite(head.data(), 1, head.size(), file_) != head.size() ||
      std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)
    return make_error(tmp_path_ + ": write failed (" + std::strerror(errno) + ")");
  std::fclose(file_);
  file_ = nullptr;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    return make_error(path_ + ": rename failed (" + std::strerror(errno) + ")");
  return {};
}

namespace {

Status parse_packets(std::span<const std::uint8_t> bytes, const std::string& name, Recording& rec) {
  std::size_t at = 0;
  while (at < bytes.size()) {
    if (bytes.size() - at < kPacketHeaderBytes)
      return make_error(name + ": section PKTS: truncated packet header at byte " + std::to_string(at));
    const std::uint32_t length = load_u32(bytes, at);
    if (length > kMaxPacketBytes || length > rec.packet_capacity)
      return make_error(name + ": section PKTS: packet at byte " + std::to_string(at) + " of " +
                        std::to_string(length) + " bytes (more than the packet capacity)");
    if (bytes.size() - at - kPacketHeaderBytes < length)
      return make_error(name + ": section PKTS: packet at byte " + std::to_string(at) + " runs past the end");
    rec.packet_offsets.push_back(at);
    at += kPacketHeaderBytes + length;
  }
  rec.packets.assign(bytes.begin(), bytes.end());
  return {};
}

Status parse_tables(const std::map<std::string, std::span<const std::uint8_t>>& sections, const std::string& name,
                    Recording& rec) {
  for (const char* tag : {"INFO", "FWVR", "SERL", "PRMS", "P0TB", "PKTS"})
    if (!sections.count(tag)) return make_error(name + ": section " + tag + " missing");
  rec.info = parse_info(sections.at("INFO"));
  if (auto it = rec.info.find("packet_capacity"); it != rec.info.end()) {
    char* end = nullptr;
    const unsigned long cap = std::strtoul(it->second.c_str(), &end, 10);
    if (end == it->second.c_str() || *end != 0 || cap == 0 || cap > kMaxPacketBytes)
      return make_error(name + ": section INFO: packet_capacity '" + it->second + "' is not 1.." +
                        std::to_string(kMaxPacketBytes));
    rec.packet_capacity = cap;
  }
  auto fw = parse_firmware_versions(sections.at("FWVR"));
  if (!fw) return make_error(name + ": section FWVR: " + fw.error().message);
  auto serial = parse_serial_page(sections.at("SERL"));
  if (!serial) return make_error(name + ": section SERL: " + serial.error().message);
  auto params = parse_depth_params(sections.at("PRMS"));
  if (!params) return make_error(name + ": section PRMS: " + params.error().message);
  auto p0 = parse_p0_tables(sections.at("P0TB"));
  if (!p0) return make_error(name + ": section P0TB: " + p0.error().message);
  rec.tables = {std::move(*fw), std::move(*serial), *params, std::move(*p0)};
  return parse_packets(sections.at("PKTS"), name, rec);
}

}  // namespace

Result<Recording> parse_recording(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.size() < kHeaderBytes)
    return make_error(name + ": " + std::to_string(bytes.size()) + " bytes, too short for a header");
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return make_error(name + ": not a kinect2 record file (bad magic)");
  const std::uint16_t major = load_u16(bytes, 8);
  if (major != kRecordFormatMajor)
    return make_error(name + ": format " + std::to_string(major) + "." + std::to_string(load_u16(bytes, 10)) +
                      " (this reader knows " + std::to_string(kRecordFormatMajor) + ".x)");
  const std::uint32_t count = load_u32(bytes, 12);
  if (count > kMaxSections) return make_error(name + ": " + std::to_string(count) + " sections (at most 16)");
  if (load_u64(bytes, 16) != bytes.size())
    return make_error(name + ": file is " + std::to_string(bytes.size()) + " bytes, header says " +
                      std::to_string(load_u64(bytes, 16)));
  const std::size_t head_bytes = kHeaderBytes + count * kTableEntryBytes;
  if (bytes.size() < head_bytes) return make_error(name + ": section table runs past the end");
  std::vector<std::uint8_t> head(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(head_bytes));
  store_u64(head, 24, 0);
  if (XXH3_64bits(head.data(), head.size()) != load_u64(bytes, 24)) return make_error(name + ": header hash mismatch");
  std::map<std::string, std::span<const std::uint8_t>> sections;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t at = kHeaderBytes + i * kTableEntryBytes;
    const std::string tag(reinterpret_cast<const char*>(bytes.data() + at), 4);
    const std::uint64_t offset = load_u64(bytes, at + 8), size = load_u64(bytes, at + 16);
    if (offset < head_bytes || offset > bytes.size() || size > bytes.size() - offset)
      return make_error(name + ": section " + tag + ": out of the file's bounds");
    const auto section = bytes.subspan(offset, size);
    if (XXH3_64bits(section.data(), section.size()) != load_u64(bytes, at + 24))
      return make_error(name + ": section " + tag + ": hash mismatch");
    sections[tag] = section;
  }
  Recording rec;
  if (auto s = parse_tables(sections, name, rec); !s) return s.error();
  return rec;
}

Result<Recording> read_recording(const std::string& path) {
  auto bytes = read_file_bytes(path);
  if (!bytes) return bytes.error();
  const auto& b = *bytes;
  return parse_recording({reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}, path);
}

}  // namespace kiosk::hal::kinect2
