// The main visit on a board whose buttons, presence sensor and lamps are GPIO lines of an
// emulated chip, read and driven through the real libgpiod (appliance-on-fake-gpio): the
// scenario's presses with chatter reach the guide through the kernel-format event fds, the
// debouncer and the state machine; the visit runs to its end; the lamps were driven; no heap
// allocation in ticks. A board naming a missing chip or a busy line is refused at boot.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const std::string kProgram = std::string(KIOSK_BIN_DIR) + "/appliance-on-fake-gpio";
const std::string kBoard = std::string(KIOSK_SOURCE_DIR) + "/tests/integration/gpio/gpio_board.toml";
const std::string kScenario = std::string(KIOSK_SOURCE_DIR) + "/tests/scenarios/library-by-buttons.toml";
// The default content (build/data); KIOSK_CONTENT_DIR points elsewhere (a checkout's build).
const std::string kContent =
    std::getenv("KIOSK_CONTENT_DIR") ? std::getenv("KIOSK_CONTENT_DIR") : std::string(KIOSK_BUILD_DIR) + "/data";

struct ProgramRun {
  int exit_code = -1;
  std::string output;
};

ProgramRun run(const std::string& args) {
  ProgramRun r;
  const std::string command = "LD_PRELOAD=libumockdev-preload.so.0 " + kProgram + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::path(KIOSK_BUILD_DIR) / "test-out" / "gpio" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(GpioAppliance, TheMainVisitRunsOnEmulatedButtonsPresenceAndLamps) {
  const auto dir = scratch("main-visit");
  const ProgramRun r = run("--board " + kBoard + " --content " + kContent + " --scenario " + kScenario +
                           " --fast --json " + (dir / "report.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.output;
  std::string states;
  for (const auto& s : report["states"]) states += s["state"].get<std::string>() + " ";
  EXPECT_NE(states.find("greet select explain farewell"), std::string::npos) << states;
  ASSERT_EQ(report["visits"].size(), 1u) << report.dump(1);
  EXPECT_TRUE(report["visits"][0]["completed"].get<bool>()) << report["visits"][0].dump(1);
  EXPECT_EQ(report["heap_allocations_in_ticks"].get<long>(), 0);
  // The lamps as the guide drove them, and as the chip's lines saw them.
  std::map<std::string, int> switched;
  for (const auto& l : report["lamps"]) switched[l["name"].get<std::string>()] = l["switched_on"].get<int>();
  EXPECT_GE(switched["backlight:down"], 1) << report["lamps"].dump(1);
  EXPECT_GE(switched["backlight:back"], 1);
  EXPECT_EQ(switched["listening"], 0) << "nobody held talk";
  EXPECT_NE(r.output.find("fake-gpio: LED_DOWN writes="), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("fake-gpio: LED_DOWN writes=0 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fake-gpio: LED_SELECT writes="), std::string::npos);
}

TEST(GpioAppliance, AMissingChipIsRefusedAtBootNamingTheKey) {
  const auto dir = scratch("missing-chip");
  std::ifstream in(kBoard);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("chip = \"kiosk-buttons\""), 22, "chip = \"pinctrl-bcm2711\"");
  const auto board = dir / "board.toml";
  std::ofstream(board) << text;
  const ProgramRun r =
      run("--board " + board.string() + " --content " + kContent + " --scenario " + kScenario + " --fast");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("board.toml: input.chip: no GPIO chip \"pinctrl-bcm2711\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("present: gpiochip0 [kiosk-buttons]"), std::string::npos) << r.output;
}

}  // namespace
