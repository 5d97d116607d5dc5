// The hot swap in guide-appliance on the sim board: tests/scenarios/library-with-update.toml
// delivers a bundle (v1, made here from the default content) while the visitor chooses. The
// visit completes on the old content; the swap happens only at the attract state after it;
// the new content passes its health check (marked good) and the report, --update-status and
// the log say v1 in slot a runs; no tick allocated and none overran across the swap. Then an
// idle box with the options in board.toml's [update] instead of flags.
#include <sys/socket.h>
#include <sys/un.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/motion_format.hpp"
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
                    const std::string& scenario = "library-with-update.toml", const std::string& env = "") {
    const std::string cmd = env + std::string(KIOSK_BIN_DIR) + "/guide-appliance --board " + board + " --scenario " +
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

// systemd's notify socket, bound before the run; the datagrams queue until read after it (no
// watchdog is asked for, so they are a handful: READY and the STATUS= lines).
class NotifySocket {
 public:
  explicit NotifySocket(std::string path) : path_(std::move(path)) {
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path_.c_str());
    bound_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  bool bound() const { return bound_; }
  const std::string& path() const { return path_; }
  // The last STATUS= text received.
  std::string last_status() {
    std::string last;
    char buffer[4096];
    for (ssize_t n; (n = ::recv(fd_, buffer, sizeof buffer, 0)) > 0;) {
      const std::string text(buffer, static_cast<std::size_t>(n));
      if (auto at = text.find("STATUS="); at != std::string::npos)
        last = text.substr(at + 7, text.find('\n', at) - at - 7);
    }
    return last;
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

// A motion blob every check accepts and no box can play: each joint's rest offset is finite
// (3e38 m, under FLT_MAX), as the format asks, but forward kinematics adds and rotates them,
// which overflows float: the guide's model pose is infinite or NaN from its first frame. The
// validation checks what each record says (finite, in range, indices that point somewhere);
// what the values do together on this box is the health check's: 15 frames with a finite pose,
// rendered and presented. (Were the validator to bound rest offsets, this content would be
// refused at install and the test's ASSERT on the install would say so.)
TEST_F(HotSwap, ContentThatFailsTheHealthCheckIsRolledBackAndSaysWhy) {
  auto v1 = install_bundle(config_, bundle({.version = 1, .min_firmware = "0.1"}), "test");
  ASSERT_TRUE(v1) << v1.error().message;
  ASSERT_TRUE(mark_good(config_));
  const std::string overflowing = damaged("motion.blob", motion::kTagSkeleton, [](std::vector<std::byte>& bytes) {
    for (std::size_t j = 1; j < bytes.size() / sizeof(motion::JointRecord); ++j)
      edit_record<motion::JointRecord>(j, [](motion::JointRecord& r) {
        for (float& c : r.rest_offset_m) c = 3e38f;
      })(bytes);
  });
  const std::string v2 = bundle({.version = 2, .min_firmware = "0.1", .motion = overflowing});
  {  // what the installer will run: every validation passes (the test is about what it cannot see)
    UpdateConfig scratch = config_;
    scratch.data_dir = dir_ / "scratch";
    auto checked = install_bundle(scratch, v2, "test");
    ASSERT_TRUE(checked) << "the validator refuses it now: " << checked.error().message;
  }
  fs::copy_file(v2, dir_ / "inbox/v2.bundle");
  std::ofstream(dir_ / "idle.toml") << "[scenario]\nname = \"idle\"\nduration_s = 20\n";
  NotifySocket notify((dir_ / "notify.sock").string());
  ASSERT_TRUE(notify.bound());
  ASSERT_EQ(run_appliance(std::string(KIOSK_SOURCE_DIR) + "/board/sim/board.toml", flags(), "idle.toml",
                          "NOTIFY_SOCKET=" + notify.path() + " "),
            0)
      << log_;
  ASSERT_FALSE(report_.is_discarded()) << log_;
  EXPECT_EQ(report_["heap_allocations_in_ticks"], 0) << log_;

  // v2 swapped in, failed its frames, and v1 from slot a was built and swapped back.
  ASSERT_EQ(report_["content_swaps"].size(), 2u) << log_;
  const auto& bad = report_["content_swaps"][0];
  EXPECT_EQ(bad["version"], 2);
  EXPECT_EQ(bad["slot"], "b");
  const std::string failed = bad["health"];
  EXPECT_TRUE(failed == "the guide's pose was not finite" || failed == "frames did not render") << bad.dump();
  const auto& back = report_["content_swaps"][1];
  EXPECT_EQ(back["version"], 1);
  EXPECT_EQ(back["slot"], "a");
  EXPECT_EQ(back["health"], "passed") << log_;  // the old content runs again: 15 good frames
  EXPECT_GT(report_["ticks"].get<std::uint64_t>(), back["tick"].get<std::uint64_t>() + 15);

  const SlotState s = state();
  EXPECT_EQ(s.active, Slot::a);
  EXPECT_EQ(s.active_version, 1u);
  EXPECT_FALSE(s.trial);
  EXPECT_EQ(s.last.outcome, Outcome::rolled_back);
  const std::string why = "health check after the swap failed: " + failed;
  EXPECT_NE(s.last.message.find(why), std::string::npos) << s.last.message;

  const auto& update = report_["content_update"];
  EXPECT_EQ(update["slot"], "a");
  EXPECT_EQ(update["version"], 1);
  EXPECT_EQ(update["last_attempt"]["outcome"], "rolled-back") << update.dump();
  EXPECT_EQ(update["last_attempt"]["version"], 2);
  EXPECT_NE(update["last_attempt"]["message"].get<std::string>().find(why), std::string::npos) << update.dump();

  const std::string status_cmd = std::string(KIOSK_BIN_DIR) + "/guide-appliance --update-status --update-data " +
                                 config_.data_dir.string() + " >'" + (dir_ / "status.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(status_cmd.c_str()), 0);
  const std::string status = text_of(dir_ / "status.log");
  EXPECT_NE(status.find("content: v1 in slot a"), std::string::npos) << status;
  EXPECT_NE(status.find("last attempt: rolled-back v2"), std::string::npos) << status;
  EXPECT_NE(status.find(why), std::string::npos) << status;

  const std::string line = notify.last_status();
  // The one STATUS= composer (firmware/service): state; visitor; content; sensors; update: ...
  EXPECT_NE(line.find("; update: content v1 (slot a); last update: rolled-back v2"), std::string::npos) << line;
  EXPECT_NE(line.find(failed), std::string::npos) << line;
  std::printf("[ health ] v2 swapped at tick %llu, failed: %s; v1 back at tick %llu (health %s); STATUS=%s\n",
              bad["tick"].get<unsigned long long>(), failed.c_str(), back["tick"].get<unsigned long long>(),
              back["health"].get<std::string>().c_str(), line.c_str());
}

}  // namespace
}  // namespace kiosk::update::testing
