#include <gtest/gtest.h>

#include "hal/display_kms/kms_display.hpp"

namespace kiosk::hal {
namespace {

TEST(KmsOptions, RotationsAreQuarterTurnsOnly) {
  EXPECT_EQ(*kms_rotation_from_degrees(270), Rotation::k270);
  auto bad = kms_rotation_from_degrees(45);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "45 is not a rotation (0, 90, 180 or 270 degrees)");
  EXPECT_FALSE(kms_rotation_from_degrees(-90));
  EXPECT_FALSE(kms_rotation_from_degrees(360));
}

TEST(KmsOptions, ApiNames) {
  EXPECT_EQ(*kms_api_from_name("legacy"), KmsApi::kLegacy);
  EXPECT_EQ(*kms_api_from_name("atomic"), KmsApi::kAtomic);
  EXPECT_EQ(*kms_api_from_name("auto"), KmsApi::kAuto);
  auto bad = kms_api_from_name("Atomic");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "\"Atomic\" is not a KMS API (auto, atomic or legacy)");
}

TEST(KmsOptions, ModeTextWithAndWithoutRefresh) {
  KmsDisplayOptions o;
  ASSERT_TRUE(kms_mode_from_text("1920x1080@60", o));
  EXPECT_EQ(o.width_px, 1920);
  EXPECT_EQ(o.height_px, 1080);
  EXPECT_EQ(o.refresh_hz, 60);
  ASSERT_TRUE(kms_mode_from_text("1280x800", o));
  EXPECT_EQ(o.refresh_hz, 0);
  ASSERT_TRUE(kms_mode_from_text("preferred", o));
  EXPECT_EQ(o.width_px, 0);
}

TEST(KmsOptions, BadModeTextIsRefused) {
  KmsDisplayOptions o;
  for (const char* bad : {"", "1920", "1920x", "x1080", "1920x1080@", "1920x1080@60Hz", "0x1080", "1920x-1",
                          "99999x1080", "1920 x 1080", "hd"}) {
    Status s = kms_mode_from_text(bad, o);
    EXPECT_FALSE(s) << bad;
    if (!s) {
      EXPECT_NE(s.error().message.find("is not a mode"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace kiosk::hal
