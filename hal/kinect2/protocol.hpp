// Kinect v2 protocol constants, from ../shared/reference/kinect2-protocol.md (§1-§3). Plain
// numbers only: the codec, the assembler, the decoder and the USB code all read them here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace kiosk::hal::kinect2 {

// §1.1 identity. 02d8 and 02c4 are the sensor; 02d9 is the adapter hub that also enumerates
// (on USB 2 hosts too). A device of any of the three ids is a sensor only if its configuration
// has the depth interface (interface 1, alt 1, iso IN 0x84).
inline constexpr std::uint16_t kVendorId = 0x045E;
inline constexpr std::array<std::uint16_t, 3> kProductIds = {0x02D8, 0x02C4, 0x02D9};

// §1.2 configuration, interfaces, endpoints.
inline constexpr int kConfiguration = 1;
inline constexpr int kControlInterface = 0;
inline constexpr int kDepthInterface = 1;
inline constexpr int kDepthAltOff = 0;
inline constexpr int kDepthAltOn = 1;
inline constexpr unsigned char kCommandOutEndpoint = 0x02;
inline constexpr unsigned char kCommandInEndpoint = 0x81;
inline constexpr unsigned char kDepthEndpoint = 0x84;
inline constexpr int kMinBytesPerInterval = 0x8400;  // 33792: refuse the device below this

// §1.3 standard requests at open.
inline constexpr std::uint8_t kSetIsochDelay = 0x31;
inline constexpr std::uint16_t kIsochDelayNs = 40;
inline constexpr std::uint8_t kSetFeature = 0x03;
inline constexpr std::uint16_t kFeatureU1Enable = 48;
inline constexpr std::uint16_t kFeatureU2Enable = 49;
inline constexpr std::uint16_t kFeatureFunctionSuspend = 0;
inline constexpr std::uint16_t kSuspendOptions = 3;  // low-power suspend + remote wake
inline constexpr unsigned kControlTimeoutMs = 1000;

// §2 command protocol.
inline constexpr std::uint32_t kRequestMagic = 0x06022009;
inline constexpr std::uint32_t kCompletionMagic = 0x0A6FE000;
inline constexpr std::size_t kRequestHeaderBytes = 20;
inline constexpr std::size_t kMaxRequestParams = 4;
inline constexpr std::size_t kCompletionBytes = 16;
inline constexpr unsigned kCommandTimeoutMs = 1000;

enum class Command : std::uint32_t {
  kReadFirmwareVersions = 0x02,
  kInitStreams = 0x09,
  kStop = 0x0A,
  kReadHardwareInfo = 0x14,
  kReadStatus = 0x16,
  kReadDataPage = 0x22,
  kReadData0x26 = 0x26,
  kSetStreaming = 0x2B,
  kSetMode = 0x4B,
};

inline constexpr std::uint32_t kFirmwareResponseBytes = 0x200;
inline constexpr std::uint32_t kHardwareInfoBytes = 0x5C;
inline constexpr std::uint32_t kStatusBytes = 4;
inline constexpr std::uint32_t kData0x26Bytes = 0x10;
inline constexpr std::uint32_t kSerialPageBytes = 0x80;
inline constexpr std::uint32_t kLargePageBytes = 0x1C0000;
inline constexpr std::uint32_t kPageSerial = 1;
inline constexpr std::uint32_t kPageP0Tables = 2;
inline constexpr std::uint32_t kPageDepthParams = 3;
inline constexpr std::uint32_t kStatusReadyAddress = 0x090000;
inline constexpr std::uint32_t kStatus0x100007 = 0x100007;
inline constexpr std::uint32_t kModeParamA = 0x00640064;
inline constexpr std::uint32_t kModeParamB = 0x00500050;

// §2.4 response layouts.
inline constexpr std::size_t kFirmwareRecordBytes = 16;
inline constexpr std::size_t kMaxFirmwareRecords = 7;
inline constexpr std::size_t kMainFirmwareRecord = 3;
inline constexpr std::size_t kDepthParamsMinBytes = 40;  // fx .. k3; the rest is unknown
inline constexpr std::size_t kP0PageMinBytes = 1302572;
inline constexpr std::array<std::size_t, 3> kP0TableOffsets = {34, 434214, 868394};

// §3 depth stream.
inline constexpr int kWidth = 512;
inline constexpr int kHeight = 424;
inline constexpr std::size_t kPixels = static_cast<std::size_t>(kWidth) * kHeight;
inline constexpr int kSubImages = 10;
inline constexpr std::size_t kSubImageBytes = 298496;  // 512 * 424 * 11 / 8
inline constexpr std::size_t kFooterBytes = 152;
inline constexpr std::size_t kSubImageWithFooterBytes = kSubImageBytes + kFooterBytes;
inline constexpr std::size_t kRawFrameBytes = kSubImageBytes * kSubImages;  // footers stripped
inline constexpr int kWordsPerRow = 352;                                    // u16 per packed row
inline constexpr std::size_t kRowBytes = kWordsPerRow * 2;
inline constexpr std::uint16_t kAllSubImagesMask = 0x3FF;
inline constexpr std::size_t kIsoPacketBytes = 33792;
inline constexpr std::int64_t kDeviceTickNs = 125'000;  // footer timestamps: 0.125 ms

// Footer fields (byte offsets, u32 LE).
inline constexpr std::size_t kFooterMagic0 = 0;
inline constexpr std::size_t kFooterTimestamp = 8;
inline constexpr std::size_t kFooterSequence = 12;
inline constexpr std::size_t kFooterSubsequence = 16;
inline constexpr std::size_t kFooterLength = 20;

}  // namespace kiosk::hal::kinect2
