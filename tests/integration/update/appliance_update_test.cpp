// Content updates at boot in guide-appliance on the sim board: content installed into a slot
// runs on trial at the next boot, its first frames pass the health check and mark it good;
// --update-status says so; a slot damaged on disk is not run: the box boots the fallback and
// records why.
#include <fstream>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

class ApplianceUpdate : public UpdateFixture {
 protected:
  int run_appliance(std::string* out, double duration_s = 3) {
    const std::string cmd =
        std::string(KIOSK_BIN_DIR) + "/guide-appliance --board " + KIOSK_SOURCE_DIR +
        "/board/sim/board.toml --scenario " + KIOSK_SOURCE_DIR + "/tests/scenarios/library-by-buttons.toml --content " +
        default_content().string() + " --fast --seconds " + std::to_string(duration_s) + " --update-data " +
        config_.data_dir.string() + " --update-key " + (dir_ / "keys/bundle.pub").string() + " --update-inbox " +
        (dir_ / "inbox").string() + " >'" + (dir_ / "appliance.log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    *out = text_of(dir_ / "appliance.log");
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
};

// Installed while the box was off (or by a run that ended before its swap): the next boot runs
// it on trial and its first frames mark it good. (A bundle arriving while the guide runs is
// swapped in at the next attract state: hot_swap_test.cpp.)
TEST_F(ApplianceUpdate, InstalledContentRunsFromTheNextBootAndPassesItsHealthCheck) {
  fs::create_directories(dir_ / "inbox");
  // min-firmware: the appliance is the project's version (0.1.0)
  auto installed = install_bundle(config_, bundle({.version = 1, .min_firmware = "0.1"}), "test");
  ASSERT_TRUE(installed) << installed.error().message;
  SlotState s = state();
  EXPECT_EQ(s.active, Slot::a);
  EXPECT_EQ(s.active_version, 1u);
  EXPECT_TRUE(s.trial);
  EXPECT_EQ(s.boot_attempts, 0u);

  std::string out;
  ASSERT_EQ(run_appliance(&out), 0) << out;  // the next boot: v1 on trial, then healthy
  s = state();
  EXPECT_EQ(s.active_version, 1u);
  EXPECT_FALSE(s.trial) << format_state(s);
  EXPECT_EQ(s.last.outcome, Outcome::marked_good) << format_state(s);

  const std::string status_cmd = std::string(KIOSK_BIN_DIR) + "/guide-appliance --update-status --update-data " +
                                 config_.data_dir.string() + " >'" + (dir_ / "status.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(status_cmd.c_str()), 0);
  EXPECT_NE(text_of(dir_ / "status.log").find("content: v1 in slot a"), std::string::npos)
      << text_of(dir_ / "status.log");
}

TEST_F(ApplianceUpdate, ADamagedSlotBootsTheFallbackAndSaysWhy) {
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
  ASSERT_TRUE(mark_good(config_));
  {
    std::fstream f(config_.slot_dir(Slot::a) / "motion.blob", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096);
    f.put('\x55');
  }
  fs::create_directories(dir_ / "inbox");
  std::string out;
  ASSERT_EQ(run_appliance(&out, 2), 0) << out;
  const SlotState s = state();
  EXPECT_EQ(s.active, Slot::factory);
  EXPECT_EQ(s.last.outcome, Outcome::rolled_back);
  EXPECT_NE(s.last.message.find("slot damaged"), std::string::npos) << s.last.message;
  EXPECT_NE(out.find("guide-appliance: content: rolled back"), std::string::npos) << out;
}

}  // namespace
}  // namespace kiosk::update::testing
