// 200 SIGKILLs at random points of `kiosk-update install` (streaming, fsync, check, switch);
// after each, the box "restarts" (kiosk-update start-run, a new process) and must run exactly
// one complete content, the old or the new: never a mix, never none.
#include <signal.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn_quiet(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

class KillTest : public UpdateFixture {};

TEST_F(KillTest, TwoHundredKillsLeaveExactlyOneCompleteContent) {
  std::map<std::uint64_t, std::string> bundles;
  const auto bundle_for = [&](std::uint64_t v) -> const std::string& {
    if (!bundles.count(v)) bundles[v] = bundle({.version = v});
    return bundles[v];
  };
  std::vector<std::string> install = {kiosk_update_bin(), "install", ""};
  for (const auto& a : common_args()) install.push_back(a);
  // How long an uninterrupted install takes here: kills land anywhere in 0..1.3x of it.
  const auto t0 = Clock::now();
  install[2] = bundle_for(1);
  ASSERT_EQ(run_tool(std::vector<std::string>(install.begin() + 1, install.end())), 0);
  const double full_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  ASSERT_TRUE(mark_good(config_));
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> when(0.0, 1.3 * full_ms);
  int kept_old = 0, got_new = 0;
  for (int kill = 0; kill < 200; ++kill) {
    const std::uint64_t old_version = state().active_version;
    install[2] = bundle_for(old_version + 1);
    const pid_t pid = spawn_quiet(install);
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(when(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    // Restart: a new process picks the content, as the appliance does at boot.
    std::string out;
    ASSERT_EQ(
        run_tool({"start-run", "--data", config_.data_dir.string(), "--factory", default_content().string()}, &out), 0)
        << "kill " << kill << ": " << out;
    const SlotState s = state();
    ASSERT_TRUE(s.active_version == old_version || s.active_version == old_version + 1) << "kill " << kill;
    auto slot = verify_slot(config_.slot_dir(s.active));
    ASSERT_TRUE(slot) << "kill " << kill << ": " << slot.error().message;
    ASSERT_EQ(slot->content_version, s.active_version) << "kill " << kill;
    if (kill % 20 == 0) {
      auto facts = check_content_dir(config_.slot_dir(s.active));
      ASSERT_TRUE(facts) << "kill " << kill << ": " << facts.error().message;
    }
    (s.active_version == old_version ? kept_old : got_new) += 1;
    ASSERT_TRUE(mark_good(config_));
  }
  std::printf("200 kills (install %.0f ms uninterrupted): old content kept %d, new content %d, broken 0\n", full_ms,
              kept_old, got_new);
  EXPECT_GT(kept_old, 0);
  EXPECT_GT(got_new, 0);
}

}  // namespace
}  // namespace kiosk::update::testing
