// The hot swap in guide-appliance on the sim board: tests/scenarios/library-with-update.toml
// delivers a bundle (v1, made here from the default content) while the visitor chooses. The
// visit completes on the old content; the swap happens only at the attract state after it;
// the new content passes its health check (marked good) and the report, --update-status and
// the log say v1 in slot a runs; no tick allocated and none overran across the swap. Then an
// idle box with the options in board.toml's [update] instead of flags.
#include <fstream>
#include <nlohmann/json.hpp>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

class HotSwap : public UpdateFixture {
 protected:
  void SetUp() override {
    UpdateFixture::SetUp();
    if (IsSkipped()) return;
    fs::create_directories(dir_ / "inbox");
    fs::copy_file(fs::path(KIOSK_SOURCE_DIR) / "tests/scenarios/library-with-update.toml",
                  dir_ / "library-with-update.toml");
    // min-firmware: the appliance is the project's version (0.1.0)
    fs::copy_file(bundle({.version = 1, .min_firmware = "0.1"}), dir_ / "library-with-update.bundle");
  }

  int run_appliance(const std::string& board, const std::string& update_flags,
                    const std::string& scenario = "library-with-update.toml") {
    const std::string cmd = std::string(KIOSK_BIN_DIR) + "/guide-appliance --board " + board + " --scenario " +
                            (dir_ / scenario).string() + " --content " + default_content().string() +
                            " --fast --json " + (dir_ / "report.json").string() + update_flags + " >'" +
                            (dir_ / "appliance.log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    log_ = text_of(dir_ / "appliance.log");
    std::ifstream in(dir_ / "report.json");
    report_ = nlohmann::json::parse(in, nullptr, false);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string flags() const {
    return " --update-data " + config_.data_dir.string() + " --update-key " + (dir_ / "keys/bundle.pub").string() +
           " --update-inbox " + (dir_ / "inbox").string();
  }

  // The first tick of the attract state that follows the visit's explanation.
  std::uint64_t attract_after_visit() const {
    bool explained = false;
    for (const auto& s : report_["states"]) {
      if (s["state"] == "explain") explained = true;
      if (explained && s["state"] == "attract") return s["tick"];
    }
    return 0;
  }

  void expect_swapped_after_the_visit() {
    ASSERT_FALSE(report_.is_discarded()) << log_;
    EXPECT_EQ(report_["heap_allocations_in_ticks"], 0) << log_;
    EXPECT_EQ(report_["overruns"], 0);
    ASSERT_EQ(report_["visits"].size(), 1u) << log_;
    const auto& visit = report_["visits"][0];
    EXPECT_TRUE(visit["completed"]) << visit.dump();
    EXPECT_EQ(visit["destination"], "library");
    const std::uint64_t attract = attract_after_visit();
    ASSERT_GT(attract, visit["start_tick"].get<std::uint64_t>()) << report_["states"].dump();
    ASSERT_EQ(report_["content_swaps"].size(), 1u) << log_;
    const auto& swap = report_["content_swaps"][0];
    // Never mid-visit: the first tick on the new content is one of the attract state after it.
    EXPECT_GT(swap["tick"].get<std::uint64_t>(), attract) << swap.dump() << "\n" << log_;
    EXPECT_EQ(swap["version"], 1);
    EXPECT_EQ(swap["slot"], "a");
    EXPECT_EQ(swap["health"], "passed") << log_;
    EXPECT_LE(swap["after_attract_s"].get<double>(), 1.0) << swap.dump();  // sim clock time
    EXPECT_NE(log_.find("installed v1 into slot a"), std::string::npos) << log_;
    EXPECT_NE(log_.find("content swap: v1 from slot a runs from tick"), std::string::npos) << log_;
    EXPECT_EQ(report_["content_update"]["version"], 1);
    EXPECT_EQ(report_["content_update"]["trial"], false);
    EXPECT_EQ(report_["content_update"]["last_attempt"]["outcome"], "marked-good") << report_["content_update"].dump();
    const SlotState s = state();
    EXPECT_EQ(s.active, Slot::a);
    EXPECT_EQ(s.active_version, 1u);
    EXPECT_FALSE(s.trial) << format_state(s);
    std::printf(
        "[ hot swap ] swap %.3f s after it could (attract, build there), built in %.2f s off the tick, taken %.3f s "
        "after "
        "ready (sim clock)\n",
        swap["after_attract_s"].get<double>(), swap["build_s"].get<double>(), swap["ready_to_swap_s"].get<double>());
  }

  std::string log_;
  nlohmann::json report_;
};

TEST_F(HotSwap, AnUpdateMidVisitIsTakenAtTheNextAttractState) {
  ASSERT_EQ(run_appliance(std::string(KIOSK_SOURCE_DIR) + "/board/sim/board.toml", flags()), 0) << log_;
  expect_swapped_after_the_visit();
  const std::string status = std::string(KIOSK_BIN_DIR) + "/guide-appliance --update-status --update-data " +
                             config_.data_dir.string() + " >'" + (dir_ / "status.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(status.c_str()), 0);
  EXPECT_NE(text_of(dir_ / "status.log").find("content: v1 in slot a"), std::string::npos)
      << text_of(dir_ / "status.log");
}

// No visitor: the box stays in attract, so the bundle found in the inbox at boot is swapped in
// as soon as it is built. Every option comes from board.toml's [update].
TEST_F(HotSwap, BoardTomlUpdateTableGivesTheOptions) {
  std::string board = text_of(fs::path(KIOSK_SOURCE_DIR) / "board/sim/board.toml");
  board += "\n[update]\ndata_dir = \"data\"\ninbox = \"inbox\"\nkeys = [\"keys/bundle.pub\"]\n";
  std::ofstream(dir_ / "board.toml") << board;
  std::ofstream(dir_ / "idle.toml") << "[scenario]\nname = \"idle\"\nduration_s = 10\n";
  fs::copy_file(dir_ / "library-with-update.bundle", dir_ / "inbox/v1.bundle");
  ASSERT_EQ(run_appliance((dir_ / "board.toml").string(), "", "idle.toml"), 0) << log_;
  ASSERT_FALSE(report_.is_discarded()) << log_;
  EXPECT_EQ(report_["heap_allocations_in_ticks"], 0) << log_;
  ASSERT_EQ(report_["content_swaps"].size(), 1u) << log_;
  EXPECT_EQ(report_["content_swaps"][0]["version"], 1);
  EXPECT_EQ(report_["content_swaps"][0]["health"], "passed") << log_;
  EXPECT_EQ(report_["content_update"]["last_attempt"]["outcome"], "marked-good") << log_;
  const std::string status = std::string(KIOSK_BIN_DIR) + "/guide-appliance --update-status --board " +
                             (dir_ / "board.toml").string() + " >'" + (dir_ / "status.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(status.c_str()), 0);
  EXPECT_NE(text_of(dir_ / "status.log").find("content: v1 in slot a"), std::string::npos)
      << text_of(dir_ / "status.log");
}

}  // namespace
}  // namespace kiosk::update::testing
