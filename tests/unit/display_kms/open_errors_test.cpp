// The real backend's refusals on a machine with no such card (no kernel device needed).
#include <gtest/gtest.h>

#include "hal/display_kms/kms_display.hpp"

namespace kiosk::hal {
namespace {

TEST(KmsOpen, AMissingCardIsNamed) {
  KmsDisplayOptions o;
  o.device = "/dev/dri/card97";
  auto d = open_kms_display(o);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message, "/dev/dri/card97: cannot open (No such file or directory)");
}

TEST(KmsOpen, ANonDrmFileIsRefusedNotCrashedOn) {
  KmsDisplayOptions o;
  o.device = "/dev/null";
  auto d = open_kms_display(o);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message.rfind("/dev/null: ", 0), 0u) << d.error().message;
}

TEST(KmsOpen, ListOutputsSaysWhenThereIsNoCard) {
  auto text = list_kms_outputs();
  if (text) GTEST_SKIP() << "this machine has DRM cards:\n" << *text;
  EXPECT_EQ(text.error().message, "no DRM card found (no /dev/dri/card*)");
}

}  // namespace
}  // namespace kiosk::hal
