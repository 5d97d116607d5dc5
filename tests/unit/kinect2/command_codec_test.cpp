// The command protocol's bytes: requests as the sheet lays them out, completions, and each
// response parser on good, short and wrong answers (errors name the command).
#include <gtest/gtest.h>

#include <cmath>

#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/command_codec.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Codec, RequestLayoutAndRoundTrip) {
  const std::uint32_t params[] = {3};
  const RequestPacket p = encode_request(7, Command::kReadDataPage, 0x1C0000, params);
  ASSERT_EQ(p.size, 24u);
  EXPECT_EQ(load_u32(p.view(), 0), 0x06022009u);
  EXPECT_EQ(load_u32(p.view(), 4), 7u);
  EXPECT_EQ(load_u32(p.view(), 8), 0x1C0000u);
  EXPECT_EQ(load_u32(p.view(), 12), 0x22u);
  EXPECT_EQ(load_u32(p.view(), 16), 0u);
  EXPECT_EQ(load_u32(p.view(), 20), 3u);
  auto d = decode_request(p.view());
  ASSERT_TRUE(d);
  EXPECT_EQ(d->command, 0x22u);
  EXPECT_EQ(d->param_count, 1u);
  EXPECT_EQ(encode_request(0, Command::kInitStreams, 0, {}).size, 20u);
  const std::uint32_t four[] = {1, 0, 2, 3};
  EXPECT_EQ(encode_request(0, Command::kSetMode, 0, four).size, 36u);
  EXPECT_FALSE(decode_request(std::span(p.bytes).first(22)));
}

TEST(Kinect2Codec, CompletionChecksMagicAndSequence) {
  const auto c = encode_completion(5);
  EXPECT_TRUE(check_completion(c, 5, "INIT_STREAMS"));
  const Status wrong = check_completion(c, 6, "INIT_STREAMS");
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("INIT_STREAMS"), std::string::npos);
  auto bad = c;
  bad[0] ^= 1;
  EXPECT_FALSE(check_completion(bad, 5, "X"));
  EXPECT_FALSE(check_completion(std::span(c).first(12), 5, "X"));
}

TEST(Kinect2Codec, FirmwareVersionsMainRecordIsThree) {
  const DeviceTables t = make_synthetic_tables(1, "057120633647");
  auto bytes = encode_firmware_versions(t.firmware);
  bytes.resize(0x200, 0);
  auto fw = parse_firmware_versions(bytes);
  ASSERT_TRUE(fw) << fw.error().message;
  EXPECT_EQ(fw->main().text(), "4.0.3917.0");
  EXPECT_EQ(fw->records.size(), 7u);
  auto short_answer = parse_firmware_versions(std::span(bytes).first(40));
  ASSERT_FALSE(short_answer);
  EXPECT_NE(short_answer.error().message.find("READ_FIRMWARE_VERSIONS"), std::string::npos);
  std::vector<std::uint8_t> zeros(0x200, 0);
  EXPECT_FALSE(parse_firmware_versions(zeros));
}

TEST(Kinect2Codec, SerialPageEveryOtherByte) {
  auto page = encode_serial_page("057120633647");
  auto s = parse_serial_page(page);
  ASSERT_TRUE(s);
  EXPECT_EQ(*s, "057120633647");
  page[2] = 0x07;
  EXPECT_FALSE(parse_serial_page(page));
  std::vector<std::uint8_t> empty(0x80, 0);
  EXPECT_FALSE(parse_serial_page(empty));
}

TEST(Kinect2Codec, DepthParamsOffsetsAndPlausibility) {
  DepthCameraParams p{368.1f, 368.1f, 261.7f, 202.52f, 0.0841f, -0.2716f, 0.1019f, 0, 0};
  auto bytes = encode_depth_params(p);
  EXPECT_EQ(bytes.size(), 92u);
  EXPECT_FLOAT_EQ(load_f32(bytes, 12), 261.7f);
  EXPECT_FLOAT_EQ(load_f32(bytes, 36), 0.1019f);
  auto back = parse_depth_params(bytes);
  ASSERT_TRUE(back);
  EXPECT_FLOAT_EQ(back->cy, 202.52f);
  EXPECT_FLOAT_EQ(back->k2, -0.2716f);
  EXPECT_FALSE(parse_depth_params(std::span(bytes).first(30)));
  store_f32(bytes, 0, std::nanf(""));
  auto nan = parse_depth_params(bytes);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("READ_DATA_PAGE(0x3)"), std::string::npos);
}

TEST(Kinect2Codec, P0TablesAtTheirOffsets) {
  const DeviceTables t = make_synthetic_tables(2, "1");
  auto bytes = encode_p0_tables(t.p0);
  EXPECT_EQ(bytes.size(), 1302572u);
  EXPECT_EQ(load_u16(bytes, 34), t.p0.table[0][0]);
  EXPECT_EQ(load_u16(bytes, 434214 + 2 * 1000), t.p0.table[1][1000]);
  EXPECT_EQ(load_u16(bytes, 868394 + 2 * (kPixels - 1)), t.p0.table[2][kPixels - 1]);
  auto back = parse_p0_tables(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->table[2], t.p0.table[2]);
  EXPECT_FALSE(parse_p0_tables(std::span(bytes).first(1302571)));
}

TEST(Kinect2Codec, CommandNamesCarryTheParameter) {
  const std::uint32_t page[] = {2};
  EXPECT_EQ(command_name(Command::kReadDataPage, page), "READ_DATA_PAGE(0x2)");
  EXPECT_EQ(command_name(Command::kInitStreams), "INIT_STREAMS");
}

}  // namespace
}  // namespace kiosk::hal::kinect2
