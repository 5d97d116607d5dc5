#include <gtest/gtest.h>

#include "update/firmware_version.hpp"

namespace kiosk::update {
namespace {

FirmwareVersion v(const char* text) { return *parse_firmware_version(text); }

TEST(FirmwareVersion, ComparesComponentByComponent) {
  EXPECT_LT(v("1.9"), v("1.10"));
  EXPECT_EQ(v("1.4"), v("1.4.0"));
  EXPECT_GT(v("2"), v("1.99.99"));
  EXPECT_EQ(v("0.3.1").text(), "0.3.1");
}

TEST(FirmwareVersion, RefusesOtherSpellings) {
  for (const char* bad : {"", ".", "1.", ".1", "1..2", "v1", "1.2.3.4.5", "1.-2", "1 2", "9999999999"})
    EXPECT_FALSE(parse_firmware_version(bad)) << bad;
}

}  // namespace
}  // namespace kiosk::update
