// The record file: a written recording reads back (tables, packets), and damaged files are
// refused with the file, the section and what is wrong: a flipped byte, a truncation, a newer
// major version, an unfinished write leaving nothing behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "core/file_io.hpp"
#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"
#include "hal/kinect2/record_file.hpp"

namespace kiosk::hal::kinect2 {
namespace {

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("kinect2_") + name + std::to_string(::getpid())))
      .string();
}

RecordedResponses responses_of(const DeviceTables& t) {
  return {encode_firmware_versions(t.firmware), encode_serial_page(t.serial), encode_depth_params(t.params),
          encode_p0_tables(t.p0)};
}

std::vector<std::uint8_t> write_sample(const std::string& path) {
  const DeviceTables t = make_synthetic_tables(4, "012345678901");
  auto w = RecordWriter::create(path, {{"serial", t.serial}, {"packet_capacity", "33792"}}, responses_of(t));
  EXPECT_TRUE(w);
  std::vector<std::uint8_t> packet(33792, 0x5A);
  EXPECT_TRUE(w->append_packet(100, true, packet));
  EXPECT_TRUE(w->append_packet(200, false, std::span(packet).first(10)));
  EXPECT_TRUE(w->append_packet(300, true, {}));
  EXPECT_TRUE(w->finish());
  auto bytes = read_file_bytes(path);
  EXPECT_TRUE(bytes);
  std::vector<std::uint8_t> out(bytes->size());
  std::memcpy(out.data(), bytes->data(), out.size());
  return out;
}

TEST(Kinect2Record, RoundTrip) {
  const std::string path = temp_path("roundtrip");
  write_sample(path);
  auto rec = read_recording(path);
  ASSERT_TRUE(rec) << rec.error().message;
  EXPECT_EQ(rec->tables.serial, "012345678901");
  EXPECT_EQ(rec->tables.firmware.main().text(), "4.0.3917.0");
  EXPECT_EQ(rec->tables.p0.table[1], make_synthetic_tables(4, "x").p0.table[1]);
  ASSERT_EQ(rec->packet_count(), 3u);
  EXPECT_EQ(rec->packet(0).data.size(), 33792u);
  EXPECT_FALSE(rec->packet(1).status_ok);
  EXPECT_EQ(rec->packet(2).host_time_ns, 300);
  EXPECT_EQ(rec->info.at("serial"), "012345678901");
  std::filesystem::remove(path);
}

TEST(Kinect2Record, DamageIsNamed) {
  const std::string path = temp_path("damage");
  const auto good = write_sample(path);
  std::filesystem::remove(path);
  auto flipped = good;
  flipped[flipped.size() - 5] ^= 0x10;
  auto r = parse_recording(flipped, "cap.k2r");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "cap.k2r: section PKTS: hash mismatch");
  auto truncated = std::vector<std::uint8_t>(good.begin(), good.begin() + 1000);
  EXPECT_FALSE(parse_recording(truncated, "cap.k2r"));
  auto newer = good;
  store_u16(newer, 8, 2);
  auto n = parse_recording(newer, "cap.k2r");
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("format 2.0"), std::string::npos);
  auto header = good;
  header[40] ^= 1;
  auto h = parse_recording(header, "cap.k2r");
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().message.find("header hash mismatch"), std::string::npos);
}

TEST(Kinect2Record, UnfinishedWriteLeavesNothing) {
  const std::string path = temp_path("unfinished");
  {
    const DeviceTables t = make_synthetic_tables(4, "012345678901");
    auto w = RecordWriter::create(path, {}, responses_of(t));
    ASSERT_TRUE(w);
    EXPECT_TRUE(w->append_packet(1, true, std::vector<std::uint8_t>(100, 1)));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

}  // namespace
}  // namespace kiosk::hal::kinect2
