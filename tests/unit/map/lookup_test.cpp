#include "map/destination_lookup.hpp"

#include <gtest/gtest.h>

#include "map_fixture.hpp"

namespace kiosk::map::testing {
namespace {

TestMap two_places() {
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}}, {{"a", "b"}, {"b", "c"}}, "a");
  add_destination(s, "library", "b", "Central Library", "中央図書館", {"books", "としょかん"});
  add_destination(s, "cafeteria", "c", "Student Cafeteria", "学生食堂", {"lunch"});
  return compile_or_fail(s);
}

TEST(Lookup, FindsById) { EXPECT_EQ(find_destination(two_places().view, "cafeteria"), 1u); }

TEST(Lookup, FindsByEnglishNameIgnoringCaseAndSpacing) {
  auto m = two_places();
  EXPECT_EQ(find_destination(m.view, "central library"), 0u);
  EXPECT_EQ(find_destination(m.view, "  Central   LIBRARY "), 0u);
  EXPECT_EQ(find_destination(m.view, "student-cafeteria"), 1u);
}

TEST(Lookup, FindsByJapaneseNameAndAlias) {
  auto m = two_places();
  EXPECT_EQ(find_destination(m.view, "学生食堂"), 1u);
  EXPECT_EQ(find_destination(m.view, "\xE3\x80\x80中央図書館"), 0u);  // ideographic space
  EXPECT_EQ(find_destination(m.view, "としょかん"), 0u);
  EXPECT_EQ(find_destination(m.view, "Lunch"), 1u);
}

TEST(Lookup, UnknownOrEmptyFindsNothing) {
  auto m = two_places();
  EXPECT_FALSE(find_destination(m.view, "gym").has_value());
  EXPECT_FALSE(find_destination(m.view, "").has_value());
  EXPECT_FALSE(find_destination(m.view, "library x").has_value());
}

}  // namespace
}  // namespace kiosk::map::testing
