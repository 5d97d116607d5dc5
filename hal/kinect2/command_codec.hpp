// The command protocol's bytes (§2): request packets, the completion, and the responses the
// driver reads (firmware versions, serial page, depth camera parameters, P0 tables). Pure
// functions over byte spans; every parser names the command and what is wrong.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/kinect2/protocol.hpp"

namespace kiosk::hal::kinect2 {

// "READ_DATA_PAGE(3)", "INIT_STREAMS", ... for error messages.
std::string command_name(Command command, std::span<const std::uint32_t> params = {});

struct RequestPacket {
  std::array<std::uint8_t, kRequestHeaderBytes + 4 * kMaxRequestParams> bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

// At most kMaxRequestParams parameters (more are refused by the caller's contract: asserts).
RequestPacket encode_request(std::uint32_t sequence, Command command, std::uint32_t max_response_bytes,
                             std::span<const std::uint32_t> params);

struct DecodedRequest {
  std::uint32_t sequence = 0;
  std::uint32_t max_response_bytes = 0;
  std::uint32_t command = 0;
  std::array<std::uint32_t, kMaxRequestParams> params{};
  std::size_t param_count = 0;
};
// The device side (emulators, record replays): a request as sent on 0x02.
Result<DecodedRequest> decode_request(std::span<const std::uint8_t> bytes);

// 16 bytes, word0 = kCompletionMagic, word1 = sequence.
std::array<std::uint8_t, kCompletionBytes> encode_completion(std::uint32_t sequence);
// Ok when `bytes` is the completion of `sequence`; else an error naming `what` (the command).
Status check_completion(std::span<const std::uint8_t> bytes, std::uint32_t sequence, const std::string& what);
bool is_completion(std::span<const std::uint8_t> bytes);

struct FirmwareVersion {
  std::uint16_t major = 0, minor = 0;
  std::uint32_t revision = 0, build = 0;
  std::string text() const;  // "4.0.3917.0"
};
struct FirmwareVersions {
  std::vector<FirmwareVersion> records;  // at most 7
  FirmwareVersion main() const {
    return records.size() > kMainFirmwareRecord ? records[kMainFirmwareRecord] : FirmwareVersion{};
  }
};
Result<FirmwareVersions> parse_firmware_versions(std::span<const std::uint8_t> bytes);
std::vector<std::uint8_t> encode_firmware_versions(const FirmwareVersions& versions);

// Page 1: every other byte until NUL; printable ASCII, 1..32 characters.
Result<std::string> parse_serial_page(std::span<const std::uint8_t> bytes);
std::vector<std::uint8_t> encode_serial_page(const std::string& serial);

// Page 3: the IR camera's intrinsics and Brown distortion.
struct DepthCameraParams {
  float fx = 365.0f, fy = 365.0f, cx = 256.0f, cy = 212.0f;
  float k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
};
Result<DepthCameraParams> parse_depth_params(std::span<const std::uint8_t> bytes);
std::vector<std::uint8_t> encode_depth_params(const DepthCameraParams& params);

// Page 2: three 512 x 424 u16 tables, rows as the device sends them (see depth_decoder.hpp for
// how rows are indexed).
struct P0Tables {
  std::array<std::vector<std::uint16_t>, 3> table;  // kPixels each
};
Result<P0Tables> parse_p0_tables(std::span<const std::uint8_t> bytes);
std::vector<std::uint8_t> encode_p0_tables(const P0Tables& tables);

// Everything the driver reads from a sensor before streaming: what the decoder needs, and what
// `kinect2-probe info` prints and a record file keeps.
struct DeviceTables {
  FirmwareVersions firmware;
  std::string serial;
  DepthCameraParams params;
  P0Tables p0;
};

// The raw answers behind DeviceTables, as a record file keeps them.
struct RecordedResponses {
  std::vector<std::uint8_t> firmware, serial_page, depth_params, p0_page;
};

}  // namespace kiosk::hal::kinect2
