// The scenario reader: a good file reads completely; every bad value is an error naming the
// file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/wav.hpp"
#include "hal/sim/scenario.hpp"

namespace kiosk::hal::sim {
namespace {

constexpr const char* kGood = R"(
[scenario]
name = "library-by-buttons"
duration_s = 75
noise_floor_dbfs = -55

[[person]]
name = "visitor"
height_m = 1.72
path = [ { at_s = 1.0, x = 3.2, z = 3.5 },
         { at_s = 4, x = 0.8, z = 1.4 } ]

[[level]]
at_s = 3.0
line = "presence"
active = true

[[press]]
at_s = 8.0
line = "down"
chatter = 3
)";

std::string error_of(const std::string& text, const std::filesystem::path& base = "/nonexistent") {
  auto s = parse_scenario(text, "s.toml", base);
  return s ? std::string("no error") : s.error().message;
}

TEST(Scenario, GoodFileReadsEveryField) {
  auto s = parse_scenario(kGood, "s.toml", "/nonexistent");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->name, "library-by-buttons");
  EXPECT_EQ(s->duration_s, 75);
  EXPECT_EQ(s->noise_floor_dbfs, -55);
  ASSERT_EQ(s->people.size(), 1u);
  EXPECT_FLOAT_EQ(s->people[0].height_m, 1.72f);
  ASSERT_EQ(s->people[0].path.size(), 2u);
  EXPECT_EQ(s->people[0].path[1].at_s, 4.0);
  EXPECT_FLOAT_EQ(s->people[0].path[1].floor_xz_m.y(), 1.4f);
  ASSERT_EQ(s->levels.size(), 1u);
  EXPECT_EQ(s->levels[0].line, "presence");
  EXPECT_EQ(s->levels[0].source_line, 13);
  ASSERT_EQ(s->presses.size(), 1u);
  EXPECT_EQ(s->presses[0].chatter, 3);
  EXPECT_EQ(s->presses[0].hold_s, 0.12);
  EXPECT_EQ(s->presses[0].source_line, 18);
}

TEST(Scenario, NegativeTimeNamesFileLineAndKey) {
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nline = \"up\"\nat_s = -1\n"),
            "s.toml:5: press.at_s: must be >= 0");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[level]]\nat_s = -0.5\nline = \"presence\"\n"),
            "s.toml:4: level.at_s: must be >= 0");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\nduration_s = 0\n"), "s.toml:3: scenario.duration_s: must be > 0");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[person]]\npath = [{at_s = -2, x = 0, z = 1}]\n"),
            "s.toml:4: person.path.at_s: must be >= 0");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[audio]]\nat_s = 1e300\nwav = \"a.wav\"\n"),
            "s.toml:4: audio.at_s: must be <= 1000000");
}

TEST(Scenario, UnsortedPathKeysAreRefused) {
  EXPECT_EQ(
      error_of(
          "[scenario]\nname = \"x\"\n[[person]]\npath = [\n {at_s = 2, x = 0, z = 1},\n {at_s = 1, x = 0, z = 1}]\n"),
      "s.toml:6: person.path.at_s: keys must be sorted: 1 is not after 2");
}

TEST(Scenario, WrongTypesAreRefused) {
  EXPECT_EQ(error_of("[scenario]\nname = 3\n"), "s.toml:2: scenario.name: must be a string");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = \"soon\"\nline = \"up\"\n"),
            "s.toml:4: press.at_s: must be a number");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = 1\nline = \"up\"\nchatter = 1.5\n"),
            "s.toml:6: press.chatter: must be an integer");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[level]]\nat_s = 1\nline = \"up\"\nactive = 1\n"),
            "s.toml:6: level.active: must be true or false");
  EXPECT_EQ(error_of("press = 4\n[scenario]\nname = \"x\"\n"),
            "s.toml:1: press: must be an array of tables ([[press]])");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[person]]\npath = [1, 2]\n"),
            "s.toml:4: person.path: must be tables { at_s, x, z }");
}

TEST(Scenario, MissingKeysAndUnknownKeysAreRefused) {
  EXPECT_EQ(error_of("name = \"x\"\n"), "s.toml:1: name: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[other]\n"), "s.toml:1: other: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of(""), "s.toml:1: scenario: missing table [scenario]");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = 1\n"), "s.toml:3: press.line: missing");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = 1\nline = \"up\"\nhold = 2\n"),
            "s.toml:6: press.hold: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[person]]\nname = \"v\"\n"), "s.toml:3: person.path: missing");
}

TEST(Scenario, OutOfRangeValuesAreRefused) {
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = 1\nline = \"up\"\nhold_s = 0.01\nchatter = 5\n"),
            "s.toml:7: press.chatter: the bounces (2 x chatter x chatter_ms) outlast hold_s");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[press]]\nat_s = 1\nline = \"up\"\nchatter = -1\n"),
            "s.toml:6: press.chatter: must be in [0, 100]");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[person]]\nheight_m = 3.5\npath = [{at_s = 0, x = 0, z = 1}]\n"),
            "s.toml:4: person.height_m: must be in [0.5, 2.5]");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\nnoise_floor_dbfs = 3\n"),
            "s.toml:3: scenario.noise_floor_dbfs: must be in [-140, 0]");
}

TEST(Scenario, MissingWavFileIsRefusedWithItsPath) {
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[audio]]\nat_s = 1\nwav = \"clips/none.wav\"\n", "/tmp/nothing"),
            "s.toml:5: audio.wav: no such file: /tmp/nothing/clips/none.wav");
}

TEST(Scenario, WavPathIsRelativeToTheScenarioFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("scenario_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "clips");
  ASSERT_TRUE(write_wav_atomic((dir / "clips/a.wav").string(), 16000, 1, std::vector<std::int16_t>(16, 0)));
  auto s = parse_scenario("[scenario]\nname = \"x\"\n[[audio]]\nat_s = 1\nwav = \"clips/a.wav\"\n", "s.toml", dir);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->audio[0].wav, dir / "clips/a.wav");
  std::filesystem::remove_all(dir);
}

// [[event]] bundle = ...: a content bundle arriving at at_s (or at), relative to the scenario
// file, sorted by time; a missing file, a missing or doubled time, an unknown key are refused.
TEST(Scenario, BundleEventsArriveInTimeOrder) {
  const auto dir = std::filesystem::temp_directory_path() / ("scenario_bundle_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "bundles");
  for (const char* name : {"bundles/v2.bundle", "bundles/v3.bundle"}) std::ofstream(dir / name) << "x";
  auto s = parse_scenario(
      "[scenario]\nname = \"x\"\n[[event]]\nat_s = 20.0\nbundle = \"bundles/v3.bundle\"\n"
      "[[event]]\nat = 12.5\nbundle = \"bundles/v2.bundle\"\n",
      "s.toml", dir);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->bundles.size(), 2u);
  EXPECT_EQ(s->bundles[0].at_s, 12.5);
  EXPECT_EQ(s->bundles[0].bundle, dir / "bundles/v2.bundle");
  EXPECT_EQ(s->bundles[1].at_s, 20.0);
  EXPECT_EQ(s->bundles[1].source_line, 3);
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[event]]\nat_s = 1\nbundle = \"none.bundle\"\n", dir.string()),
            "s.toml:5: event.bundle: no such file: " + (dir / "none.bundle").string());
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[event]]\nbundle = \"bundles/v2.bundle\"\n", dir.string()),
            "s.toml:3: event.at_s: give the time as at_s (or at), once");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[event]]\nat_s = -1\nbundle = \"bundles/v2.bundle\"\n", dir.string()),
            "s.toml:4: event.at_s: must be >= 0");
  EXPECT_EQ(error_of("[scenario]\nname = \"x\"\n[[event]]\nat_s = 1\nbundle = \"bundles/v2.bundle\"\nkind = 1\n",
                     dir.string()),
            "s.toml:6: event.kind: unknown key (no such setting here: a typo?)");
  std::filesystem::remove_all(dir);
}

TEST(Scenario, TomlSyntaxErrorNamesTheLineAndColumn) {
  const std::string e = error_of("[scenario]\nname = \"x\"\nduration_s = = 3\n");
  EXPECT_EQ(e.rfind("s.toml:3:14: ", 0), 0u) << e;  // file:line:column, as every config reader says it
}

TEST(Scenario, PersonIsInTheRoomOnlyBetweenFirstAndLastKey) {
  Person p;
  p.path = {{1.0, {0, 1}}, {3.0, {2, 3}}};
  Eigen::Vector2f xz;
  EXPECT_FALSE(person_floor_at(p, 0.99, &xz));
  ASSERT_TRUE(person_floor_at(p, 2.0, &xz));
  EXPECT_FLOAT_EQ(xz.x(), 1.0f);
  EXPECT_FLOAT_EQ(xz.y(), 2.0f);
  EXPECT_TRUE(person_floor_at(p, 3.0, &xz));
  EXPECT_FALSE(person_floor_at(p, 3.01, &xz));
}

}  // namespace
}  // namespace kiosk::hal::sim
