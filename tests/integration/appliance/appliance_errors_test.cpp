// Malformed board and scenario files, and missing content: a clear error naming the file (and
// the line and key), exit code 1, never a crash.
#include <gtest/gtest.h>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

std::string write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

ApplianceRun run_with(const std::string& board, const std::string& scenario, const std::string& content = kContent) {
  return run_command(kAppliance + " --board " + board + " --content " + content + " --scenario " + scenario +
                     " --fast --seconds 1");
}

const std::string kScenario = kScenarios + "/library-by-buttons.toml";

TEST(ApplianceErrors, ABadBoardValueIsNamedByLineAndKey) {
  const auto dir = scratch_dir("errors-board");
  const std::string board = write(dir, "board.toml", "[board]\nname = \"x\"\n[display]\nwidth_px = \"wide\"\n");
  const ApplianceRun r = run_with(board, kScenario);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("board.toml:4: display.width_px: must be a number"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, ABoardWhereNobodyCouldChooseIsRefused) {
  const auto dir = scratch_dir("errors-lines");
  const std::string board = write(dir, "board.toml", "[board]\nname = \"x\"\n[[input.line]]\nname = \"presence\"\n");
  const ApplianceRun r = run_with(board, kScenario);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("a visitor could not choose anything"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, AScenarioSyntaxErrorIsNamed) {
  const auto dir = scratch_dir("errors-scenario");
  const std::string scenario = write(dir, "broken.toml", "[scenario\nname = 1\n");
  const ApplianceRun r = run_with(kSimBoard, scenario);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("broken.toml:1"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, AScenarioPressingALineTheBoardDoesNotHaveIsNamed) {
  const auto dir = scratch_dir("errors-line-name");
  const std::string scenario =
      write(dir, "typo.toml", "[scenario]\nname = \"t\"\nduration_s = 2\n[[press]]\nat_s = 1.0\nline = \"dwn\"\n");
  const ApplianceRun r = run_with(kSimBoard, scenario);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("typo.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dwn"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, TheSimBoardNeedsAScenario) {
  const ApplianceRun r = run_command(kAppliance + " --board " + kSimBoard + " --content " + kContent + " --fast");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--scenario"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, MissingContentIsNamed) {
  const auto dir = scratch_dir("errors-content");
  const ApplianceRun r = run_with(kSimBoard, kScenario, dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("motion.blob"), std::string::npos) << r.output;
}

TEST(ApplianceErrors, UnknownOptionsAreRefused) {
  const ApplianceRun r = run_command(kAppliance + " --bored x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown option '--bored'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("guide-appliance --help"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace kiosk::testing
