// Decoding frames encoded by the forward model from known scenes, with synthetic P0 tables and
// distorted intrinsics: accuracy and coverage with the filters off and on, the layout helpers,
// the undistortion, rejection of weak and saturated returns.
#include <gtest/gtest.h>

#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/pixel_layout.hpp"
#include "kinect2_scenes.hpp"

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Layout, CompandingCoversTheSheetsRange) {
  EXPECT_EQ(companded_magnitude(0), 0);
  EXPECT_EQ(companded_magnitude(255), 255);
  EXPECT_EQ(companded_magnitude(257), 258);
  EXPECT_EQ(companded_magnitude(1023), 16320);
  const auto table = make_code_table();
  EXPECT_EQ(table[1024], kSaturatedValue);
  EXPECT_EQ(table[1024 + 5], -5.0f);
  for (int c = 1; c < 1024; ++c) EXPECT_GT(companded_magnitude(c), companded_magnitude(c - 1));
}

TEST(Kinect2Layout, RowsAndColumnsArePermutations) {
  std::vector<int> rows(kHeight, 0), slots(kWidth, 0);
  for (int y = 0; y < kHeight; ++y) ++rows[static_cast<std::size_t>(stored_row(y))];
  for (int x = 0; x < kWidth; ++x) ++slots[static_cast<std::size_t>(packed_slot(x))];
  for (int v : rows) EXPECT_EQ(v, 1);
  for (int v : slots) EXPECT_EQ(v, 1);
  EXPECT_EQ(stored_row(0), 212);
  EXPECT_EQ(stored_row(423), 0);
}

TEST(Kinect2Undistort, InvertsTheBrownModel) {
  const DeviceTables t = make_synthetic_tables(3, "000000000003");
  const UndistortedRays rays = undistort_pixels(t.params);
  for (std::size_t i : {std::size_t{0}, kPixels / 2 + 17, kPixels - 1, std::size_t{511}}) {
    double xd, yd;
    distort(t.params, rays.xu[i], rays.yu[i], xd, yd);
    const double x = static_cast<double>(i % kWidth), y = static_cast<double>(i / kWidth);
    EXPECT_NEAR(xd, (x + 0.5 - t.params.cx) / t.params.fx, 1e-6);
    EXPECT_NEAR(yd, (y + 0.5 - t.params.cy) / t.params.fy, 1e-6);
  }
}

struct RoundTrip {
  std::vector<std::uint16_t> truth, decoded;
  DecodeStats stats;
};

RoundTrip round_trip(const DecoderSettings& settings, const SceneReturn& scene = {}, double t_s = 0) {
  const DeviceTables tables = make_synthetic_tables(11, "000000000011");
  RoundTrip rt;
  rt.truth = test::room_with_people(tables, t_s);
  RawFrame frame;
  RawFrameEncoder(tables, scene).encode(rt.truth, frame);
  auto decoder = DepthDecoder::create(tables, settings);
  EXPECT_TRUE(decoder);
  rt.decoded.assign(kPixels, 0);
  rt.stats = decoder->decode(frame, rt.decoded);
  return rt;
}

TEST(Kinect2Decoder, FiltersOffDecodesTheSceneWithinFiveMillimetres) {
  const RoundTrip rt = round_trip({});
  const test::Comparison c = test::compare(rt.truth, rt.decoded);
  ASSERT_GT(c.in_range, kPixels / 2);
  EXPECT_LE(c.median_error_mm, 5.0);
  EXPECT_LE(c.p95_error_mm, 10.0);
  EXPECT_GE(c.valid_share, 0.98);
  RecordProperty("median_error_mm", std::to_string(c.median_error_mm));
  RecordProperty("valid_share", std::to_string(c.valid_share));
}

TEST(Kinect2Decoder, FiltersOnKeepsTheSceneButItsEdges) {
  DecoderSettings s;
  s.bilateral_filter = true;
  s.edge_filter = true;
  const RoundTrip rt = round_trip(s);
  const test::Comparison c = test::compare(rt.truth, rt.decoded);
  EXPECT_LE(c.median_error_mm, 5.0);
  EXPECT_GE(c.valid_share, 0.9);
}

TEST(Kinect2Decoder, NothingOutsideTheRangeAndNoDeadColumns) {
  const RoundTrip rt = round_trip({});
  for (std::size_t i = 0; i < kPixels; ++i) {
    if (rt.decoded[i] == 0) continue;
    EXPECT_GE(rt.decoded[i], 500);
    EXPECT_LE(rt.decoded[i], 4500);
  }
  for (int y = 0; y < kHeight; ++y) {
    EXPECT_EQ(rt.decoded[static_cast<std::size_t>(y) * kWidth], 0);
    EXPECT_EQ(rt.decoded[static_cast<std::size_t>(y) * kWidth + kWidth - 1], 0);
  }
}

TEST(Kinect2Decoder, WeakReturnsAreRejected) {
  SceneReturn weak;
  weak.amplitude_at_1m = 1.0f;
  weak.amplitude_min = 0.5f;
  const RoundTrip rt = round_trip({}, weak);
  EXPECT_LT(rt.stats.valid_pixels, kPixels / 100);
}

TEST(Kinect2Decoder, SaturatedPixelsAreRejected) {
  const DeviceTables tables = make_synthetic_tables(5, "000000000005");
  std::vector<std::uint16_t> truth(kPixels, 2000);
  for (std::size_t i = 0; i < kPixels / 2; ++i) truth[i] = 250;  // nearer than 0.3 m: saturates
  SceneReturn scene;
  scene.saturate_nearer_than_min = true;
  RawFrame frame;
  RawFrameEncoder(tables, scene).encode(truth, frame);
  auto decoder = DepthDecoder::create(tables, {});
  ASSERT_TRUE(decoder);
  std::vector<std::uint16_t> out(kPixels);
  decoder->decode(frame, out);
  for (std::size_t i = 0; i < kPixels / 2; ++i) ASSERT_EQ(out[i], 0) << i;
  EXPECT_NEAR(out[kPixels * 3 / 4 + 100], 2000, 5);
}

TEST(Kinect2Decoder, FarPlaneBeyondOneWrapOfTheFastFrequencies) {
  const DeviceTables tables = make_synthetic_tables(2, "000000000002");
  for (std::uint16_t z : {600, 1874, 1876, 3751, 4400}) {
    std::vector<std::uint16_t> truth(kPixels, z);
    RawFrame frame;
    RawFrameEncoder(tables).encode(truth, frame);
    auto decoder = DepthDecoder::create(tables, {});
    ASSERT_TRUE(decoder);
    std::vector<std::uint16_t> out(kPixels);
    decoder->decode(frame, out);
    const test::Comparison c = test::compare(truth, out);
    EXPECT_LE(c.median_error_mm, 3.0) << z;
    EXPECT_GE(c.valid_share, 0.98) << z;
  }
}

TEST(Kinect2Decoder, ReportsTheSensorsIntrinsics) {
  const DeviceTables tables = make_synthetic_tables(1, "000000000001");
  auto decoder = DepthDecoder::create(tables, {});
  ASSERT_TRUE(decoder);
  EXPECT_EQ(decoder->intrinsics().fx_px, tables.params.fx);
  EXPECT_EQ(decoder->intrinsics().cy_px, tables.params.cy);
  EXPECT_EQ(decoder->intrinsics().width_px, 512);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
