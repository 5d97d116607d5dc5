// The main visit with a spoken request instead of the list: the visitor holds the talk
// button and says "take me to the library" (espeak-ng + sox, made here at test time, fed by
// the sim microphone on its noise floor); the guide shows what it heard, the visitor confirms
// with select, and the guide explains the route to the Library.
#include <gtest/gtest.h>

#include <vector>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

bool have(const char* program) {
  return std::system(("command -v " + std::string(program) + " > /dev/null 2>&1").c_str()) == 0;
}

std::string spoken_scenario(const std::filesystem::path& dir) {
  return R"([scenario]
name = "library-by-voice"
duration_s = 40
noise_floor_dbfs = -42          # a hall with people in it

[[person]]
name = "visitor"
path = [ { at_s = 0.5, x = 3.0, z = 3.2 }, { at_s = 3.5, x = 0.1, z = 1.5 },
         { at_s = 30.0, x = 0.1, z = 1.5 }, { at_s = 34.0, x = -2.6, z = 3.4 } ]

[[level]]
at_s = 3.6
line = "presence"
active = true

[[press]]
at_s = 8.0
line = "talk"
hold_s = 3.0
chatter = 2

[[audio]]
at_s = 8.1
wav = ")" +
         (dir / "library.wav").string() + R"("

[[press]]
at_s = 13.5
line = "select"
chatter = 2

[[level]]
at_s = 32.0
line = "presence"
active = false
)";
}

TEST(ApplianceSpeech, ASpokenRequestIsConfirmedAndExplained) {
  if (!have("espeak-ng") || !have("sox")) GTEST_SKIP() << "espeak-ng and sox make the test audio";
  const auto dir = scratch_dir("library-by-voice");
  const std::string raw = (dir / "raw.wav").string(), wav = (dir / "library.wav").string();
  ASSERT_EQ(std::system(("espeak-ng -v en-us -s 150 -w " + raw + " 'take me to the library'").c_str()), 0);
  ASSERT_EQ(std::system(("sox " + raw + " -r 16000 -c 1 -b 16 -e signed-integer " + wav + " pad 0.2 0.3").c_str()), 0);
  std::ofstream(dir / "scenario.toml") << spoken_scenario(dir);
  const ApplianceRun run =
      run_command(kAppliance + " --board " + kSimBoard + " --content " + kContent + " --scenario " +
                  (dir / "scenario.toml").string() + " --fast --json " + (dir / "report.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json report = read_json(dir / "report.json");
  ASSERT_TRUE(report["speech"]["ready"].get<bool>()) << report["speech"].dump();
  ASSERT_GE(report["speech"]["heard"].size(), 1u) << report["speech"].dump();
  EXPECT_EQ(report["speech"]["heard"][0]["destination"], "library") << report["speech"].dump();
  std::vector<std::string> states;
  for (const auto& s : report["states"]) states.push_back(s["state"].get<std::string>());
  EXPECT_EQ(states, (std::vector<std::string>{"greet", "select", "confirm", "explain", "farewell", "attract"}));
  ASSERT_EQ(report["visits"].size(), 1u);
  EXPECT_EQ(report["visits"][0]["destination"], "library");
  EXPECT_TRUE(report["visits"][0]["completed"].get<bool>());
  EXPECT_EQ(report["heap_allocations_in_ticks"].get<int>(), 0);
}

}  // namespace
}  // namespace kiosk::testing
