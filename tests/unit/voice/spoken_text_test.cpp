// Shown text -> what espeak-ng is given: unit abbreviations after a number are said in full,
// other text is kept as it is, and every spoken byte maps back onto the shown text.
#include <gtest/gtest.h>

#include "voice/spoken_text.hpp"

namespace kiosk::voice {
namespace {

TEST(SpokenText, SaysMetresAndKilometresInFull) {
  SpokenText s;
  make_spoken_text("Go straight for about 60 m, then 1.5 km, then 1 m.", s);
  EXPECT_EQ(s.text, "Go straight for about 60 metres, then 1.5 kilometres, then 1 metre.");
}

TEST(SpokenText, LeavesOtherLettersAlone) {
  SpokenText s;
  make_spoken_text("I'm at Main Library m 3 mm, room 5 meters", s);
  EXPECT_EQ(s.text, "I'm at Main Library m 3 mm, room 5 meters");
  ASSERT_EQ(s.shown_offset_bytes.size(), s.text.size() + 1);
  for (std::size_t i = 0; i <= s.text.size(); ++i) EXPECT_EQ(s.shown_offset_bytes[i], i);
}

TEST(SpokenText, MapsEverySpokenByteBackOntoTheShownText) {
  SpokenText s;
  const std::string shown = "about 60 m, Café";
  make_spoken_text(shown, s);
  ASSERT_EQ(s.shown_offset_bytes.size(), s.text.size() + 1);
  const std::size_t metres = s.text.find("metres");
  EXPECT_EQ(s.shown_offset_bytes[metres], shown.find(" m,") + 1);
  EXPECT_EQ(s.shown_offset_bytes[metres + 6], shown.find(','));  // the word's end
  EXPECT_EQ(s.shown_offset_bytes[s.text.find("Café")], shown.find("Café"));
  EXPECT_EQ(s.shown_offset_bytes.back(), shown.size());
}

}  // namespace
}  // namespace kiosk::voice
