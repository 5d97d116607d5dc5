#include <gtest/gtest.h>

#include "firmware/update/slot_state.hpp"
#include "firmware/update/update_status.hpp"

namespace kiosk::update {
namespace {

SlotState sample() {
  SlotState s;
  s.active = Slot::b;
  s.active_version = 9;
  s.has_previous = true;
  s.previous = Slot::a;
  s.previous_version = 8;
  s.trial = true;
  s.boot_attempts = 2;
  s.highest_version = 9;
  s.last = {"2026-12-21T13:40:00Z", "http:http://x/c.bundle", Outcome::installed, 9,
            "installed into slot b\nsecond line"};
  return s;
}

TEST(SlotState, RoundTripsThroughText) {
  auto back = parse_state(format_state(sample()), "state");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->active, Slot::b);
  EXPECT_EQ(back->active_version, 9u);
  EXPECT_TRUE(back->has_previous);
  EXPECT_EQ(back->previous, Slot::a);
  EXPECT_TRUE(back->trial);
  EXPECT_EQ(back->boot_attempts, 2u);
  EXPECT_EQ(back->last.outcome, Outcome::installed);
  EXPECT_EQ(back->last.message, "installed into slot b second line");  // one line on disk
}

TEST(SlotState, RefusesUnknownMissingAndDamagedKeys) {
  const std::string good = format_state(sample());
  EXPECT_FALSE(parse_state(good + "colour blue\n", "s"));
  EXPECT_FALSE(parse_state(good + "trial no\n", "s"));
  std::string missing = good;
  missing.erase(missing.find("trial yes\n"), 10);
  EXPECT_FALSE(parse_state(missing, "s"));
  std::string bad = good;
  bad.replace(bad.find("active b"), 8, "active c");
  EXPECT_FALSE(parse_state(bad, "s"));
  EXPECT_FALSE(parse_state("", "s"));
}

TEST(SlotState, StatusSaysSlotVersionTrialAndLastAttempt) {
  const std::string text = status_text(sample());
  EXPECT_NE(text.find("v9 in slot b (on trial"), std::string::npos) << text;
  EXPECT_NE(text.find("fallback: v8 in slot a"), std::string::npos) << text;
  EXPECT_NE(text.find("last attempt: installed v9 from http:"), std::string::npos) << text;
  EXPECT_NE(status_json(sample()).find("\"slot\": \"b\""), std::string::npos);
  EXPECT_EQ(status_line(sample()), "content v9 (slot b, trial); last update: installed v9");
}

TEST(SlotState, StatusLineSaysWhyARollbackOrRefusalHappened) {
  SlotState s = sample();
  s.active = Slot::a;
  s.active_version = 8;
  s.trial = false;
  s.last = {"2026-12-21T13:41:00Z", "health", Outcome::rolled_back, 9, "rolled back from slot b (v9): pose not finite"};
  EXPECT_EQ(status_line(s),
            "content v8 (slot a); last update: rolled-back v9: rolled back from slot b (v9): pose not finite");
  s.last = {"2026-12-21T13:42:00Z", "inbox:x", Outcome::refused, 10, "x: downgrade\nrefused"};
  EXPECT_EQ(status_line(s), "content v8 (slot a); last update: refused v10: x: downgrade refused");  // one line
}

}  // namespace
}  // namespace kiosk::update
