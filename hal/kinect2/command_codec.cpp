#include "hal/kinect2/command_codec.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2 {

namespace {

const char* base_name(Command command) {
  switch (command) {
    case Command::kReadFirmwareVersions:
      return "READ_FIRMWARE_VERSIONS";
    case Command::kInitStreams:
      return "INIT_STREAMS";
    case Command::kStop:
      return "STOP";
    case Command::kReadHardwareInfo:
      return "READ_HARDWARE_INFO";
    case Command::kReadStatus:
      return "READ_STATUS";
    case Command::kReadDataPage:
      return "READ_DATA_PAGE";
    case Command::kReadData0x26:
      return "READ_DATA_0x26";
    case Command::kSetStreaming:
      return "SET_STREAMING";
    case Command::kSetMode:
      return "SET_MODE";
  }
  return "COMMAND";
}

Error parse_error(const char* what, const std::string& problem) {
  return make_error(std::string(what) + ": " + problem);
}

bool plausible(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

std::string command_name(Command command, std::span<const std::uint32_t> params) {
  char buf[64];
  std::string name = base_name(command);
  if (base_name(command) == std::string("COMMAND")) {
    std::snprintf(buf, sizeof buf, "COMMAND_0x%02X", static_cast<unsigned>(command));
    name = buf;
  }
  if (!params.empty()) {
    std::snprintf(buf, sizeof buf, "(0x%X)", params[0]);
    name += buf;
  }
  return name;
}

RequestPacket encode_request(std::uint32_t sequence, Command command, std::uint32_t max_response_bytes,
                             std::span<const std::uint32_t> params) {
  assert(params.size() <= kMaxRequestParams);
  RequestPacket packet;
  packet.size = kRequestHeaderBytes + 4 * params.size();
  std::span<std::uint8_t> out(packet.bytes);
  store_u32(out, 0, kRequestMagic);
  store_u32(out, 4, sequence);
  store_u32(out, 8, max_response_bytes);
  store_u32(out, 12, static_cast<std::uint32_t>(command));
  store_u32(out, 16, 0);
  for (std::size_t i = 0; i < params.size(); ++i) store_u32(out, kRequestHeaderBytes + 4 * i, params[i]);
  return packet;
}

Result<DecodedRequest> decode_request(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kRequestHeaderBytes || (bytes.size() - kRequestHeaderBytes) % 4 != 0 ||
      bytes.size() > kRequestHeaderBytes + 4 * kMaxRequestParams)
    return make_error("request: " + std::to_string(bytes.size()) + " bytes (want 20 + 4 * N, N <= 4)");
  if (load_u32(bytes, 0) != kRequestMagic) return make_error("request: bad magic");
  DecodedRequest r;
  r.sequence = load_u32(bytes, 4);
  r.max_response_bytes = load_u32(bytes, 8);
  r.command = load_u32(bytes, 12);
  r.param_count = (bytes.size() - kRequestHeaderBytes) / 4;
  for (std::size_t i = 0; i < r.param_count; ++i) r.params[i] = load_u32(bytes, kRequestHeaderBytes + 4 * i);
  return r;
}

std::array<std::uint8_t, kCompletionBytes> encode_completion(std::uint32_t sequence) {
  std::array<std::uint8_t, kCompletionBytes> out{};
  store_u32(out, 0, kCompletionMagic);
  store_u32(out, 4, sequence);
  return out;
}

bool is_completion(std::span<const std::uint8_t> bytes) {
  return bytes.size() == kCompletionBytes && load_u32(bytes, 0) == kCompletionMagic;
}

Status check_completion(std::span<const std::uint8_t> bytes, std::uint32_t sequence, const std::string& what) {
  if (bytes.size() != kCompletionBytes)
    return make_error(what + ": completion of " + std::to_string(bytes.size()) + " bytes (want 16)");
  if (load_u32(bytes, 0) != kCompletionMagic) return make_error(what + ": completion has a bad magic");
  if (load_u32(bytes, 4) != sequence)
    return make_error(what + ": completion for sequence " + std::to_string(load_u32(bytes, 4)) + ", sent " +
                      std::to_string(sequence));
  return {};
}

std::string FirmwareVersion::text() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(revision) + "." +
         std::to_string(build);
}

Result<FirmwareVersions> parse_firmware_versions(std::span<const std::uint8_t> bytes) {
  const char* what = "READ_FIRMWARE_VERSIONS";
  const std::size_t count = std::min(bytes.size() / kFirmwareRecordBytes, kMaxFirmwareRecords);
  if (count <= kMainFirmwareRecord)
    return parse_error(what, std::to_string(bytes.size()) + " bytes, too short for the main record (record 3)");
  FirmwareVersions out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t at = i * kFirmwareRecordBytes;
    const std::uint32_t maj_min = load_u32(bytes, at);
    out.records.push_back({static_cast<std::uint16_t>(maj_min >> 16), static_cast<std::uint16_t>(maj_min & 0xFFFF),
                           load_u32(bytes, at + 4), load_u32(bytes, at + 8)});
  }
  if (out.main().major == 0 && out.main().minor == 0 && out.main().revision == 0)
    return parse_error(what, "main record (record 3) is all zero");
  return out;
}

std::vector<std::uint8_t> encode_firmware_versions(const FirmwareVersions& versions) {
  std::vector<std::uint8_t> out(versions.records.size() * kFirmwareRecordBytes, 0);
  for (std::size_t i = 0; i < versions.records.size(); ++i) {
    const FirmwareVersion& v = versions.records[i];
    store_u32(out, i * 16, static_cast<std::uint32_t>(v.major) << 16 | v.minor);
    store_u32(out, i * 16 + 4, v.revision);
    store_u32(out, i * 16 + 8, v.build);
  }
  return out;
}

Result<std::string> parse_serial_page(std::span<const std::uint8_t> bytes) {
  const char* what = "READ_DATA_PAGE(0x1)";
  std::string serial;
  for (std::size_t i = 0; i < bytes.size() && bytes[i] != 0; i += 2) {
    if (bytes[i] < 0x21 || bytes[i] > 0x7E) return parse_error(what, "serial has a non-printable character");
    serial.push_back(static_cast<char>(bytes[i]));
  }
  if (serial.empty() || serial.size() > 32)
    return parse_error(what, "serial of " + std::to_string(serial.size()) + " characters");
  return serial;
}

std::vector<std::uint8_t> encode_serial_page(const std::string& serial) {
  std::vector<std::uint8_t> out(kSerialPageBytes, 0);
  for (std::size_t i = 0; i < serial.size() && 2 * i + 1 < out.size(); ++i)
    out[2 * i] = static_cast<std::uint8_t>(serial[i]);
  return out;
}

Result<DepthCameraParams> parse_depth_params(std::span<const std::uint8_t> bytes) {
  const char* what = "READ_DATA_PAGE(0x3)";
  if (bytes.size() < kDepthParamsMinBytes)
    return parse_error(what, std::to_string(bytes.size()) + " bytes (want at least 40)");
  DepthCameraParams p;
  p.fx = load_f32(bytes, 0);
  p.fy = load_f32(bytes, 4);
  p.cx = load_f32(bytes, 12);
  p.cy = load_f32(bytes, 16);
  p.k1 = load_f32(bytes, 20);
  p.k2 = load_f32(bytes, 24);
  p.p1 = load_f32(bytes, 28);
  p.p2 = load_f32(bytes, 32);
  p.k3 = load_f32(bytes, 36);
  if (!plausible(p.fx, 100, 2000) || !plausible(p.fy, 100, 2000))
    return parse_error(what, "focal length outside 100..2000 px");
  if (!plausible(p.cx, 0, kWidth) || !plausible(p.cy, 0, kHeight))
    return parse_error(what, "principal point outside the image");
  for (float k : {p.k1, p.k2, p.k3, p.p1, p.p2})
    if (!plausible(k, -10, 10)) return parse_error(what, "distortion coefficient outside -10..10");
  return p;
}

std::vector<std::uint8_t> encode_depth_params(const DepthCameraParams& p) {
  std::vector<std::uint8_t> out(92, 0);
  store_f32(out, 0, p.fx);
  store_f32(out, 4, p.fy);
  store_f32(out, 12, p.cx);
  store_f32(out, 16, p.cy);
  store_f32(out, 20, p.k1);
  store_f32(out, 24, p.k2);
  store_f32(out, 28, p.p1);
  store_f32(out, 32, p.p2);
  store_f32(out, 36, p.k3);
  return out;
}

Result<P0Tables> parse_p0_tables(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kP0PageMinBytes)
    return parse_error("READ_DATA_PAGE(0x2)", std::to_string(bytes.size()) + " bytes (want at least 1302572)");
  P0Tables t;
  for (std::size_t k = 0; k < 3; ++k) {
    t.table[k].resize(kPixels);
    for (std::size_t i = 0; i < kPixels; ++i) t.table[k][i] = load_u16(bytes, kP0TableOffsets[k] + 2 * i);
  }
  return t;
}

std::vector<std::uint8_t> encode_p0_tables(const P0Tables& tables) {
  std::vector<std::uint8_t> out(kP0PageMinBytes, 0);
  store_u32(out, 0, 32);
  store_u32(out, 12, static_cast<std::uint32_t>(kPixels * 2));
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < kPixels && i < tables.table[k].size(); ++i)
      store_u16(out, kP0TableOffsets[k] + 2 * i, tables.table[k][i]);
  return out;
}

}  // namespace kiosk::hal::kinect2
