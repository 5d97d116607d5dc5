// The record file of `kinect2-probe record`: what a sensor sent, to reproduce a field problem
// on a desk. Versioned and hashed like the blobs (XXH3-64 over the header + table and per
// section), written to a temp file, fsynced and renamed.
//
//   header (32 B): "K2RECORD", u16 format_major, u16 format_minor, u32 section_count,
//                  u64 file_size, u64 header_hash (of header with this field 0 + the table)
//   table: section_count x {char tag[4], u32 0, u64 offset, u64 size, u64 hash}
//   INFO  text lines key=value (serial, firmware, usb_speed, packet_capacity, mount, ...)
//   FWVR  the READ_FIRMWARE_VERSIONS response     SERL  page 1
//   PRMS  page 3 (depth camera parameters)        P0TB  page 2 (P0 tables)
//   PKTS  iso packets: {u32 length, u16 status (0 completed), u16 0, i64 host_time_ns} + bytes
//
// A reader meeting a newer major refuses; unknown sections are skipped.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/kinect2/command_codec.hpp"

namespace kiosk::hal::kinect2 {

inline constexpr std::uint16_t kRecordFormatMajor = 1;
inline constexpr std::uint16_t kRecordFormatMinor = 0;

struct PacketView {
  std::int64_t host_time_ns = 0;
  bool status_ok = true;
  std::span<const std::uint8_t> data;
};

struct Recording {
  std::map<std::string, std::string> info;
  DeviceTables tables;
  std::size_t packet_capacity = kIsoPacketBytes;
  std::vector<std::uint8_t> packets;  // the PKTS section, validated
  std::vector<std::size_t> packet_offsets;
  std::size_t packet_count() const { return packet_offsets.size(); }
  PacketView packet(std::size_t index) const;
};

// Streams packets to `path`.tmp; finish() writes the table and renames.
class RecordWriter {
 public:
  static Result<RecordWriter> create(const std::string& path, const std::map<std::string, std::string>& info,
                                     const RecordedResponses& responses);
  RecordWriter(RecordWriter&& other) noexcept;
  RecordWriter& operator=(RecordWriter&&) = delete;
  ~RecordWriter();
  Status append_packet(std::int64_t host_time_ns, bool status_ok, std::span<const std::uint8_t> data);
  Status finish();
  std::uint64_t packets() const { return packets_; }

 private:
  RecordWriter() = default;
  Status write_bytes(std::span<const std::uint8_t> bytes);
  struct Section {
    char tag[4];
    std::uint64_t offset = 0, size = 0, hash = 0;
  };
  std::string path_, tmp_path_;
  std::FILE* file_ = nullptr;
  std::vector<Section> sections_;
  void* pkts_state_ = nullptr;  // XXH3 streaming state of PKTS
  std::uint64_t offset_ = 0;
  std::uint64_t packets_ = 0;
};

// Parses and validates a whole record file already in memory; errors name `name`, the section
// and what is wrong.
Result<Recording> parse_recording(std::span<const std::uint8_t> bytes, const std::string& name);
Result<Recording> read_recording(const std::string& path);

}  // namespace kiosk::hal::kinect2
