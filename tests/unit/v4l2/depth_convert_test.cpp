// The V4L2 buffer parser: sizes checked before any read, padding skipped, depth units applied.
#include <gtest/gtest.h>

#include <vector>

#include "hal/v4l2/depth_convert.hpp"
#include "hal/v4l2/v4l2_config.hpp"

namespace kiosk::hal::v4l2 {
namespace {

std::vector<std::uint8_t> le16(std::initializer_list<std::uint16_t> values) {
  std::vector<std::uint8_t> out;
  for (std::uint16_t v : values) out.push_back(std::uint8_t(v & 0xff)), out.push_back(std::uint8_t(v >> 8));
  return out;
}

TEST(DepthConvert, CopiesLittleEndianCountsAtOneMillimetrePerCount) {
  const auto bytes = le16({0, 1, 1000, 65535});
  std::vector<std::uint16_t> out(4);
  ASSERT_EQ(convert_depth(bytes, {2, 2, 4, 1.0f}, out), BufferProblem::ok);
  EXPECT_EQ(out, (std::vector<std::uint16_t>{0, 1, 1000, 65535}));
}

TEST(DepthConvert, SkipsRowPaddingAndNeedsNoPaddingAfterTheLastRow) {
  auto bytes = le16({10, 20, 0xdead, 30, 40});  // 2 x 2, rows 6 bytes apart, last row unpadded
  std::vector<std::uint16_t> out(4);
  ASSERT_EQ(convert_depth(bytes, {2, 2, 6, 1.0f}, out), BufferProblem::ok);
  EXPECT_EQ(out, (std::vector<std::uint16_t>{10, 20, 30, 40}));
}

TEST(DepthConvert, AppliesDepthUnitsRoundingAndSaturating) {
  const auto bytes = le16({0, 5, 12345, 65535});
  std::vector<std::uint16_t> out(4);
  ASSERT_EQ(convert_depth(bytes, {4, 1, 8, 0.1f}, out), BufferProblem::ok);  // D405: 0.1 mm per count
  EXPECT_EQ(out, (std::vector<std::uint16_t>{0, 1, 1235, 6554}));
  ASSERT_EQ(convert_depth(bytes, {4, 1, 8, 2.0f}, out), BufferProblem::ok);
  EXPECT_EQ(out, (std::vector<std::uint16_t>{0, 10, 24690, 65535}));
}

TEST(DepthConvert, RefusesShortBuffersAndBadLayouts) {
  const auto bytes = le16({1, 2, 3});
  std::vector<std::uint16_t> out(4);
  EXPECT_EQ(convert_depth(bytes, {2, 2, 4, 1.0f}, out), BufferProblem::short_buffer);
  EXPECT_EQ(convert_depth(bytes, {2, 2, 3, 1.0f}, out), BufferProblem::bad_layout);  // pitch < row
  EXPECT_EQ(convert_depth(bytes, {0, 2, 4, 1.0f}, out), BufferProblem::bad_layout);
  EXPECT_EQ(convert_depth(bytes, {2, 2, 4, 0.0f}, out), BufferProblem::bad_layout);
  std::vector<std::uint16_t> small(3);
  EXPECT_EQ(convert_depth(le16({1, 2, 3, 4}), {2, 2, 4, 1.0f}, small), BufferProblem::bad_output);
  EXPECT_STREQ(describe(BufferProblem::short_buffer), "short buffer (fewer bytes than the image needs)");
}

TEST(Fourcc, NamesAndParsesFourccs) {
  EXPECT_EQ(fourcc_name(V4L2_PIX_FMT_Z16), "Z16 ");
  EXPECT_EQ(fourcc_from("Z16"), std::uint32_t(V4L2_PIX_FMT_Z16));
  EXPECT_EQ(fourcc_from("Y16 "), std::uint32_t(V4L2_PIX_FMT_Y16));
  EXPECT_EQ(fourcc_from("TOOLONG"), 0u);
  EXPECT_EQ(fourcc_name(0x01020304), "");
}

}  // namespace
}  // namespace kiosk::hal::v4l2
