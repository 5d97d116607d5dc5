// hal/gpio's config checks, before any chip is opened: each error names the key.
#include <gtest/gtest.h>

#include "hal/gpio/gpio_chip.hpp"
#include "hal/gpio/gpio_output_lines.hpp"

namespace kiosk::hal::gpio {
namespace {

GpioChipConfig two_buttons() {
  GpioChipConfig c;
  c.chip = "gpiochip0";
  c.lines = {{"up", 5u, "", true, Bias::pull_up}, {"down", std::nullopt, "BTN_DOWN", true, Bias::pull_up}};
  return c;
}

std::string error_of(const GpioChipConfig& c) {
  Status s = validate(c);
  return s ? "" : s.error().message;
}

TEST(GpioConfig, AGoodConfigPasses) { EXPECT_EQ(error_of(two_buttons()), ""); }

TEST(GpioConfig, ALineNeedsExactlyOneOfOffsetAndName) {
  GpioChipConfig c = two_buttons();
  c.lines[0].name = "BTN_UP";
  EXPECT_EQ(error_of(c), "input.line \"up\": give exactly one of offset and chip_line (the line's name)");
  c.lines[0].offset.reset();
  c.lines[0].name.clear();
  EXPECT_EQ(error_of(c), "input.line \"up\": give exactly one of offset and chip_line (the line's name)");
}

TEST(GpioConfig, KeysAreUniqueAndNamed) {
  GpioChipConfig c = two_buttons();
  c.lines[1].key = "up";
  EXPECT_EQ(error_of(c), "input.line \"up\": named twice");
  c.lines[1].key.clear();
  EXPECT_EQ(error_of(c), "input.line: a line without a name");
}

TEST(GpioConfig, AChipMustBeNamedAndTheKeyPrefixIsTheSection) {
  GpioChipConfig c = two_buttons();
  c.config_key = "output";
  c.chip.clear();
  EXPECT_EQ(error_of(c), "output.chip: empty (a path, a /dev name or the chip's label)");
}

TEST(GpioConfig, OutputsRefuseABias) {
  GpioChipConfig c = two_buttons();
  c.config_key = "output";
  auto out = GpioOutputLines::open(c);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "output.line \"up\": bias is for inputs");
}

}  // namespace
}  // namespace kiosk::hal::gpio
