// I/O faults injected into `kiosk-update install` with libfiu's POSIX preload (fiu-run -x):
// ENOSPC and EIO on write, EIO on fsync, and random faults on every POSIX I/O call. Each
// install is refused (exit 1), or, with random faults, either refused or complete; the running
// content and its slot stay intact and a retry without faults succeeds.
#include <cerrno>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

class Faults : public UpdateFixture {
 protected:
  void SetUp() override {
    UpdateFixture::SetUp();
    if (IsSkipped()) return;
    if (std::system("command -v fiu-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "fiu-run (fiu-utils) not installed";
    ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
    ASSERT_TRUE(mark_good(config_));
  }

  int install_with(const std::string& fault, std::uint64_t version, std::string* out) {
    auto args = common_args();
    args.insert(args.begin(), {"install", bundle({.version = version})});
    return run_tool(args, out, {"fiu-run", "-x", "-c", fault});
  }

  void expect_running(std::uint64_t version) {
    const SlotState s = state();
    EXPECT_EQ(s.active_version, version);
    auto slot = verify_slot(config_.slot_dir(s.active));
    ASSERT_TRUE(slot) << slot.error().message;
    EXPECT_EQ(slot->content_version, version);
    EXPECT_TRUE(check_content_dir(config_.slot_dir(s.active)));
  }
};

TEST_F(Faults, WriteAndFsyncFailuresAreRefusedAndTheRunningContentStays) {
  struct Case {
    std::string fault;
    const char* says;  // nullptr: stderr is written with write() too, so nothing can be said
  };
  const Case cases[] = {
      {"enable name=posix/io/rw/write,failinfo=" + std::to_string(ENOSPC), nullptr},
      {"enable name=posix/io/rw/write,failinfo=" + std::to_string(EIO), nullptr},
      {"enable name=posix/io/sync/fsync,failinfo=" + std::to_string(EIO), "Input/output error"},
      {"enable name=posix/io/sync/fsync,failinfo=" + std::to_string(ENOSPC), "No space left on device"},
  };
  std::uint64_t running = 1;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.fault);
    std::string out;
    EXPECT_EQ(install_with(c.fault, running + 1, &out), 1) << out;
    if (c.says) {
      EXPECT_NE(out.find(c.says), std::string::npos) << out;
    }
    expect_running(running);
    ASSERT_TRUE(install_bundle(config_, bundle({.version = running + 1}), "retry"));  // the fault gone: it works
    ASSERT_TRUE(mark_good(config_));
    ++running;
  }
}

TEST_F(Faults, RandomIoFaultsNeverLeaveAMix) {
  std::uint64_t running = 1;
  int refused = 0, installed = 0;
  for (int round = 0; round < 20; ++round) {
    std::string out;
    const int rc = install_with("enable_random name=posix/io/*,probability=0.02", running + 1, &out);
    ASSERT_TRUE(start_content_run(config_)) << out;
    const SlotState s = state();
    ASSERT_TRUE(s.active_version == running || s.active_version == running + 1) << out;
    if (rc == 0) {
      EXPECT_EQ(s.active_version, running + 1) << out;
    }
    expect_running(s.active_version);
    (s.active_version == running ? refused : installed) += 1;
    running = s.active_version;
    ASSERT_TRUE(mark_good(config_));
  }
  std::printf("random faults: %d refused, %d installed, 0 broken\n", refused, installed);
}

}  // namespace
}  // namespace kiosk::update::testing
