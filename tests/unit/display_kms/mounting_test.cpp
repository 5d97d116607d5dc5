#include <gtest/gtest.h>

#include "hal/display_kms/mounting.hpp"

namespace kiosk::hal::kms {
namespace {

constexpr DisplaySize kScanout{8, 4};  // small and non-square: a swapped axis shows

Pixel at(Rotation r, bool mirror, int x, int y) { return logical_pixel_from_scanout({r, mirror}, kScanout, {x, y}); }

TEST(KmsMounting, LogicalSizeSwapsAtQuarterTurns) {
  EXPECT_EQ(logical_size({Rotation::k0, false}, kScanout).width_px, 8);
  EXPECT_EQ(logical_size({Rotation::k90, false}, kScanout).width_px, 4);
  EXPECT_EQ(logical_size({Rotation::k90, false}, kScanout).height_px, 8);
  EXPECT_EQ(logical_size({Rotation::k180, true}, kScanout).width_px, 8);
  EXPECT_EQ(logical_size({Rotation::k270, false}, kScanout).height_px, 8);
}

TEST(KmsMounting, OnlyTheIdentityNeedsNoBlit) {
  EXPECT_FALSE(needs_blit({Rotation::k0, false}));
  EXPECT_TRUE(needs_blit({Rotation::k0, true}));
  EXPECT_TRUE(needs_blit({Rotation::k90, false}));
  EXPECT_TRUE(needs_blit({Rotation::k180, false}));
  EXPECT_TRUE(needs_blit({Rotation::k270, false}));
}

TEST(KmsMounting, IdentityMapsEveryPixelToItself) {
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const Pixel p = at(Rotation::k0, false, x, y);
      EXPECT_EQ(p.x_px, x);
      EXPECT_EQ(p.y_px, y);
    }
}

TEST(KmsMounting, Rotation90ShowsTheLogicalTopLeftAtTheScanoutTopRight) {
  // Logical image 4 wide, 8 high, turned clockwise: its top row runs down the right edge.
  const Pixel top_right = at(Rotation::k90, false, 7, 0);
  EXPECT_EQ(top_right.x_px, 0);
  EXPECT_EQ(top_right.y_px, 0);
  const Pixel bottom_right = at(Rotation::k90, false, 7, 3);
  EXPECT_EQ(bottom_right.x_px, 3);
  EXPECT_EQ(bottom_right.y_px, 0);
  const Pixel top_left = at(Rotation::k90, false, 0, 0);
  EXPECT_EQ(top_left.x_px, 0);
  EXPECT_EQ(top_left.y_px, 7);
}

TEST(KmsMounting, Rotation180IsAPointMirror) {
  const Pixel p = at(Rotation::k180, false, 1, 0);
  EXPECT_EQ(p.x_px, 6);
  EXPECT_EQ(p.y_px, 3);
}

TEST(KmsMounting, Rotation270ShowsTheLogicalTopLeftAtTheScanoutBottomLeft) {
  const Pixel p = at(Rotation::k270, false, 0, 3);
  EXPECT_EQ(p.x_px, 0);
  EXPECT_EQ(p.y_px, 0);
  const Pixel q = at(Rotation::k270, false, 0, 0);  // logical top-right
  EXPECT_EQ(q.x_px, 3);
  EXPECT_EQ(q.y_px, 0);
}

TEST(KmsMounting, MirrorFlipsLeftRightAfterTheRotation) {
  const Pixel m = at(Rotation::k0, true, 0, 1);
  EXPECT_EQ(m.x_px, 7);
  EXPECT_EQ(m.y_px, 1);
  // 90 + mirror: the logical top-left lands at the scanout's top-left.
  const Pixel r = at(Rotation::k90, true, 0, 0);
  EXPECT_EQ(r.x_px, 0);
  EXPECT_EQ(r.y_px, 0);
}

TEST(KmsMounting, EveryMountingIsABijectionOnPixels) {
  for (Rotation r : {Rotation::k0, Rotation::k90, Rotation::k180, Rotation::k270})
    for (bool mirror : {false, true}) {
      const DisplaySize l = logical_size({r, mirror}, kScanout);
      std::vector<int> hits(static_cast<std::size_t>(l.width_px * l.height_px), 0);
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
          const Pixel p = at(r, mirror, x, y);
          ASSERT_GE(p.x_px, 0);
          ASSERT_LT(p.x_px, l.width_px);
          ASSERT_GE(p.y_px, 0);
          ASSERT_LT(p.y_px, l.height_px);
          ++hits[static_cast<std::size_t>(p.y_px * l.width_px + p.x_px)];
        }
      for (int h : hits) EXPECT_EQ(h, 1) << "rotation " << rotation_name(r) << " mirror " << mirror;
    }
}

TEST(KmsMounting, BlitQuadAgreesWithThePixelMapping) {
  // Corner 0 is the scanout's top-left (clip -1, +1); its texture coordinate is GL's
  // bottom-up version of the logical point shown there.
  for (Rotation r : {Rotation::k0, Rotation::k90, Rotation::k180, Rotation::k270})
    for (bool mirror : {false, true}) {
      const auto quad = blit_quad({r, mirror});
      EXPECT_EQ(quad[0].clip_x, -1.0f);
      EXPECT_EQ(quad[0].clip_y, 1.0f);
      EXPECT_EQ(quad[3].clip_x, 1.0f);
      EXPECT_EQ(quad[3].clip_y, -1.0f);
      const Point l = logical_from_scanout({r, mirror}, {0, 0});
      EXPECT_EQ(quad[0].s, l.x);
      EXPECT_EQ(quad[0].t, 1.0f - l.y);
    }
  const auto identity = blit_quad({Rotation::k0, false});
  EXPECT_EQ(identity[0].s, 0.0f);
  EXPECT_EQ(identity[0].t, 1.0f);  // top of the screen samples the FBO's top row
  const auto r90 = blit_quad({Rotation::k90, false});
  EXPECT_EQ(r90[2].s, 0.0f);  // scanout top-right shows the logical top-left
  EXPECT_EQ(r90[2].t, 1.0f);
}

}  // namespace
}  // namespace kiosk::hal::kms
