// SimDepthSource: the empty room's floor is where geometry puts it, a person is nearer than the
// floor, the noise grows with depth, invalid pixels are few, and frames are reproducible.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"

namespace kiosk::hal::sim {
namespace {

using tracking::DepthImage;
using tracking::DepthIntrinsics;

tracking::SensorPose board_pose() { return tracking::sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f); }

Scenario one_person() {
  Scenario s;
  Person p;
  p.path = {{0.0, {0.6f, 1.5f}}, {10.0, {0.6f, 1.5f}}};
  s.people.push_back(p);
  return s;
}

std::size_t at(int u, int v) { return static_cast<std::size_t>(v) * 512 + static_cast<std::size_t>(u); }

TEST(SimDepthSource, CentrePixelOfTheEmptyRoomSeesTheFloorAtItsDepth) {
  SimDepthSettings exact;
  exact.noise = false;
  auto source = SimDepthSource::create(Scenario{}, DepthIntrinsics{}, board_pose(), exact);
  ASSERT_TRUE(source);
  DepthImage image;
  image.allocate(DepthIntrinsics{});
  ASSERT_TRUE(*(*source)->read_frame(0, 0, image));
  // The optical axis meets the floor 2.2 m / sin(35 deg) along it: that is its depth.
  EXPECT_NEAR(image.depth_mm[at(256, 212)], 2200.0 / std::sin(35.0 * M_PI / 180.0), 1.0);
  EXPECT_EQ(image.depth_mm[at(256, 0)], 0);  // the top rows look beyond 4.5 m
}

TEST(SimDepthSource, PersonIsNearerThanTheFloorBehindThem) {
  SimDepthSettings exact;
  exact.noise = false;
  auto empty = SimDepthSource::create(Scenario{}, DepthIntrinsics{}, board_pose(), exact);
  auto person = SimDepthSource::create(one_person(), DepthIntrinsics{}, board_pose(), exact);
  DepthImage a, b;
  a.allocate(DepthIntrinsics{});
  b.allocate(DepthIntrinsics{});
  ASSERT_TRUE(*(*empty)->read_frame(1'000'000'000, 0, a));
  ASSERT_TRUE(*(*person)->read_frame(1'000'000'000, 0, b));
  int nearer = 0;
  for (std::size_t i = 0; i < a.depth_mm.size(); ++i)
    nearer += b.depth_mm[i] != 0 && b.depth_mm[i] + 100 < a.depth_mm[i];
  EXPECT_GT(nearer, 5000);  // a standing person at 1.5 m covers thousands of pixels
  EXPECT_LT(nearer, 60000);
}

TEST(SimDepthSource, NoiseIsNearTheModelAndInvalidPixelsAreFew) {
  auto source = SimDepthSource::create(Scenario{}, DepthIntrinsics{}, board_pose());
  DepthImage image;
  image.allocate(DepthIntrinsics{});
  const std::size_t centre = at(256, 212);
  double sum = 0, sum2 = 0;
  int valid = 0, zeros_in_view = 0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(*(*source)->read_frame(k * 33'333'333LL, 0, image));
    if (image.depth_mm[centre] != 0) {
      sum += image.depth_mm[centre];
      sum2 += std::pow(image.depth_mm[centre], 2);
      ++valid;
    }
    if (k == 0)
      for (int v = 300; v < 424; ++v)
        for (int u = 0; u < 512; ++u) zeros_in_view += image.depth_mm[at(u, v)] == 0;
  }
  const double mean = sum / valid, sigma = std::sqrt(sum2 / valid - mean * mean);
  const double depth_m = mean / 1000;
  EXPECT_NEAR(sigma, 1.5 + 1.5 * depth_m * depth_m, 2.0);
  EXPECT_GT(valid, 190);
  EXPECT_LT(zeros_in_view, 124 * 512 / 100);  // the near floor: only the random dropouts
}

TEST(SimDepthSource, SameSeedSameFrames) {
  auto a = SimDepthSource::create(one_person(), DepthIntrinsics{}, board_pose());
  auto b = SimDepthSource::create(one_person(), DepthIntrinsics{}, board_pose());
  DepthImage x, y;
  x.allocate(DepthIntrinsics{});
  y.allocate(DepthIntrinsics{});
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(*(*a)->read_frame(k * 33'333'333LL, 0, x));
    ASSERT_TRUE(*(*b)->read_frame(k * 33'333'333LL, 0, y));
    EXPECT_EQ(x.depth_mm, y.depth_mm);
    EXPECT_EQ(x.sequence, static_cast<std::uint64_t>(k));
  }
}

TEST(SimDepthSource, WrongFrameBufferIsAnError) {
  auto source = SimDepthSource::create(Scenario{}, DepthIntrinsics{}, board_pose());
  DepthImage image;
  auto r = (*source)->read_frame(0, 0, image);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "sim depth camera: frame buffer has 0 pixels, the camera 217088");
}

}  // namespace
}  // namespace kiosk::hal::sim
