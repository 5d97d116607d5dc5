// cmake --install: into a scratch prefix and into DESTDIR, then the installed guide-appliance
// checks the installed board and finds the installed content without being told where (the
// paths beside the program, firmware/service/system_paths.hpp), from any working directory.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../appliance/run_appliance.hpp"

namespace {

namespace fs = std::filesystem;

using CommandRun = kiosk::testing::ApplianceRun;

// From / : nothing may be found relative to the working directory.
CommandRun run(const std::string& command) { return kiosk::testing::run_command("cd / && " + command); }

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KIOSK_BUILD_DIR) / "test-out" / "install" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kInstall = std::string(KIOSK_CMAKE_COMMAND) + " --install " + KIOSK_BUILD_DIR;

void expect_installed(const fs::path& root) {
  for (const char* f : {"bin/guide-appliance", "bin/kiosk-update", "bin/blobtool",
                        "share/guide-kiosk/content/motion.blob", "share/guide-kiosk/content/map.blob",
                        "share/guide-kiosk/content/poster.png", "share/guide-kiosk/content/character.blob",
                        "share/guide-kiosk/boards/sim/board.toml", "share/guide-kiosk/boards/vm/board.toml",
                        "etc/guide-kiosk/board.toml", "lib/systemd/system/guide-kiosk.service"})
    EXPECT_TRUE(fs::is_regular_file(root / f)) << root / f;
}

TEST(Install, APrefixGetsEverythingAndTheProgramFindsItsOwnBoardAndContent) {
  const fs::path prefix = scratch("prefix");
  const CommandRun install = run(kInstall + " --prefix " + prefix.string());
  ASSERT_EQ(install.exit_code, 0) << install.output;
  expect_installed(prefix);
  const std::string app = (prefix / "bin/guide-appliance").string();
  const CommandRun check = run(app + " --check-config " + (prefix / "etc/guide-kiosk/board.toml").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find((prefix / "share/guide-kiosk/content").string()), std::string::npos) << check.output;
  // No --board at all: the board beside the program.
  const CommandRun version = run(app + " --version");
  EXPECT_EQ(version.exit_code, 0) << version.output;
  EXPECT_NE(version.output.find("map.blob v"), std::string::npos) << version.output;
  std::ifstream unit(prefix / "lib/systemd/system/guide-kiosk.service");
  const std::string text((std::istreambuf_iterator<char>(unit)), {});
  EXPECT_NE(text.find("Type=notify"), std::string::npos);
  EXPECT_NE(text.find("WatchdogSec="), std::string::npos);
  EXPECT_NE(text.find("--check-config /etc/guide-kiosk/board.toml"), std::string::npos);
  fs::remove_all(prefix);
}

TEST(Install, DestdirIsHonoured) {
  const fs::path destdir = scratch("destdir");
  const CommandRun install = run("DESTDIR=" + destdir.string() + " " + kInstall + " --prefix /opt/guide-kiosk");
  ASSERT_EQ(install.exit_code, 0) << install.output;
  const fs::path root = destdir / "opt/guide-kiosk";
  expect_installed(root);
  const CommandRun check = run((root / "bin/guide-appliance").string() + " --check-config " +
                               (root / "etc/guide-kiosk/board.toml").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  fs::remove_all(destdir);
}

}  // namespace
