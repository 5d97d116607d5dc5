#include <gtest/gtest.h>

#include "fake_kms_io.hpp"
#include "hal/display_kms/output_pick.hpp"

namespace kiosk::hal::kms {
namespace {

using testing::bochs_like_device;

TEST(KmsOutputPick, FirstConnectedConnectorWhenNoneNamed) {
  const Device d = bochs_like_device();
  auto c = pick_connector(d, "");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ((*c)->name, "Virtual-1");
}

TEST(KmsOutputPick, NamedConnectorIsFound) {
  Device d = bochs_like_device();
  d.connectors[1].connected = true;
  d.connectors[1].modes = {{1920, 1080, 60, true, 0}};
  auto c = pick_connector(d, "HDMI-A-1");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ((*c)->id, 40u);
}

TEST(KmsOutputPick, AbsentConnectorListsTheExistingOnes) {
  auto c = pick_connector(bochs_like_device(), "DP-2");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().message,
            "/dev/dri/card0: no connector DP-2 (connectors: Virtual-1 (connected), HDMI-A-1 "
            "(disconnected))");
}

TEST(KmsOutputPick, NamedButDisconnectedConnectorIsRefused) {
  auto c = pick_connector(bochs_like_device(), "HDMI-A-1");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("connector HDMI-A-1 is not connected"), std::string::npos);
  EXPECT_NE(c.error().message.find("Virtual-1 (connected)"), std::string::npos);
}

TEST(KmsOutputPick, NoConnectedConnectorAtAll) {
  Device d = bochs_like_device();
  d.connectors[0].connected = false;
  auto c = pick_connector(d, "");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("no connected connector"), std::string::npos);
}

TEST(KmsOutputPick, PreferredModeWhenNoneAsked) {
  auto m = pick_mode(bochs_like_device().connectors[0], {});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->width_px, 1280);
  EXPECT_EQ(m->refresh_hz, 75);
  EXPECT_EQ(m->index, 0);
}

TEST(KmsOutputPick, FirstModeWhenNoneIsPreferred) {
  Connector c = bochs_like_device().connectors[0];
  for (Mode& m : c.modes) m.preferred = false;
  c.modes[0] = {1024, 768, 60, false, 0};
  auto m = pick_mode(c, {});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->width_px, 1024);
}

TEST(KmsOutputPick, AskedSizeTakesItsHighestRefresh) {
  Connector c = bochs_like_device().connectors[0];
  c.modes.push_back({1920, 1080, 30, false, 3});
  c.modes.push_back({1920, 1080, 50, false, 4});
  auto m = pick_mode(c, {1920, 1080, 0});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->refresh_hz, 60);
  EXPECT_EQ(m->index, 1);
  auto at50 = pick_mode(c, {1920, 1080, 50});
  ASSERT_TRUE(at50);
  EXPECT_EQ(at50->index, 4);
}

TEST(KmsOutputPick, MissingModeListsTheConnectorsModes) {
  auto m = pick_mode(bochs_like_device().connectors[0], {3840, 2160, 60});
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().message,
            "connector Virtual-1 has no mode 3840x2160@60 (modes: 1280x800@75*, 1920x1080@60, "
            "1024x768@60)");
}

TEST(KmsOutputPick, OutputUsesTheConnectorsCurrentCrtc) {
  Device d = bochs_like_device();
  d.crtc_ids = {34, 35, 36};
  d.connectors[0].possible_crtcs_mask = 0x7;
  auto o = pick_output(d, "Virtual-1", {1920, 1080, 0});
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(o->crtc_id, 35u);
  EXPECT_EQ(o->crtc_index, 1);
  EXPECT_EQ(o->mode.width_px, 1920);
}

TEST(KmsOutputPick, OutputFallsBackToTheFirstPossibleCrtc) {
  Device d = bochs_like_device();
  d.crtc_ids = {34, 35, 36};
  d.connectors[0].current_crtc_id = 0;
  d.connectors[0].possible_crtcs_mask = 0x6;  // CRTC indices 1 and 2
  auto o = pick_output(d, "", {});
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(o->crtc_id, 35u);
  EXPECT_EQ(o->crtc_index, 1);
}

TEST(KmsOutputPick, OutputWithNoUsableCrtcIsAnError) {
  Device d = bochs_like_device();
  d.connectors[0].current_crtc_id = 0;
  d.connectors[0].possible_crtcs_mask = 0x8;  // index 3: not on this device
  auto o = pick_output(d, "", {});
  ASSERT_FALSE(o);
  EXPECT_NE(o.error().message.find("none of the 1 CRTCs (possible mask 0x8)"), std::string::npos);
}

TEST(KmsOutputPick, OutputModeErrorNamesTheDevice) {
  auto o = pick_output(bochs_like_device(), "Virtual-1", {800, 600, 0});
  ASSERT_FALSE(o);
  EXPECT_EQ(o.error().message.rfind("/dev/dri/card0: connector Virtual-1 has no mode 800x600", 0), 0u);
}

}  // namespace
}  // namespace kiosk::hal::kms
