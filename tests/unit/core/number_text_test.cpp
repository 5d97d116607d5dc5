// Strict numbers from text: the whole text, in range, or an error naming the option.
#include <gtest/gtest.h>

#include "core/number_text.hpp"

namespace {

using kiosk::parse_integer;
using kiosk::parse_real;
using kiosk::parse_unsigned;

std::string message_of(const kiosk::Result<std::int64_t>& r) { return r ? "" : r.error().message; }

TEST(NumberText, TakesWholeNumbersInRange) {
  EXPECT_EQ(*parse_integer("--routes", "20", 1), 20);
  EXPECT_EQ(*parse_integer("--x", "-5", -10, 10), -5);
  EXPECT_EQ(*parse_unsigned("--seed", "18446744073709551615"), 18446744073709551615ull);
  EXPECT_DOUBLE_EQ(*parse_real("--scale", "1e-3", 0.0), 0.001);
}

TEST(NumberText, RefusesWhatAtoiAndStrtoullTookSilently) {
  EXPECT_EQ(message_of(parse_integer("--routes", "1e3", 1)), "--routes: '1e3' is not a whole number");
  EXPECT_EQ(message_of(parse_integer("--seed", "abc", 0)), "--seed: 'abc' is not a whole number");
  EXPECT_FALSE(parse_integer("--n", "", 0));
  EXPECT_FALSE(parse_integer("--n", " 3", 0));
  EXPECT_FALSE(parse_integer("--n", "3 ", 0));
  EXPECT_FALSE(parse_integer("--n", "+3", 0));
  auto wrapped = parse_unsigned("--content-version", "-1");
  ASSERT_FALSE(wrapped);
  EXPECT_EQ(wrapped.error().message, "--content-version: '-1' is not a whole number of 0 or more");
  auto overflow = parse_unsigned("--content-version", "99999999999999999999999");
  ASSERT_FALSE(overflow);
  EXPECT_NE(overflow.error().message.find("is out of range"), std::string::npos);
}

TEST(NumberText, ChecksTheRangeAndNamesTheBound) {
  EXPECT_EQ(message_of(parse_integer("--takes", "-3", 1, 999)), "--takes: '-3' is below 1");
  EXPECT_EQ(message_of(parse_integer("--takes", "1000", 1, 999)), "--takes: '1000' is above 999");
  auto rate = parse_real("--rate", "-0.5", 0.0);
  ASSERT_FALSE(rate);
  EXPECT_EQ(rate.error().message, "--rate: '-0.5' is below 0");
}

TEST(NumberText, RefusesNanAndInfinity) {
  EXPECT_FALSE(parse_real("--x", "nan", -1.0, 1.0));
  EXPECT_FALSE(parse_real("--x", "inf", 0.0));
  EXPECT_FALSE(parse_real("--x", "1.5x", 0.0));
}

TEST(NumberText, ParseIntoWritesOnlyOnSuccess) {
  int n = 7;
  EXPECT_FALSE(kiosk::parse_into("--n", "-1", n, 0));
  EXPECT_EQ(n, 7);
  EXPECT_TRUE(kiosk::parse_into("--n", "12", n, 0));
  EXPECT_EQ(n, 12);
  EXPECT_FALSE(kiosk::parse_into("--n", "3000000000", n, 0));  // over int
}

}  // namespace
