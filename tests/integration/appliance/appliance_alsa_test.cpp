// The sim board with its microphone and speaker on ALSA instead of the scenario: what a PC
// with a sound card (or the box, "hw:CARD=Sensor") runs. ALSA's "null" PCM stands in for the
// card (the test is skipped where the machine's ALSA configuration has none); a device that is
// not there is refused at boot, naming the board key and the device.
#include <gtest/gtest.h>

#include <sstream>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

// The sim board with its [audio] backends and devices replaced.
std::string alsa_board(const std::filesystem::path& dir, const std::string& capture_device,
                       const std::string& playback_device) {
  std::ifstream in(kSimBoard);
  std::stringstream text;
  text << in.rdbuf();
  std::string board = text.str();
  auto replace = [&board](const std::string& from, const std::string& to) {
    const auto at = board.find(from);
    if (at != std::string::npos) board.replace(at, from.size(), to);
    return at != std::string::npos;
  };
  EXPECT_TRUE(replace("capture_backend = \"sim\"",
                      "capture_backend = \"alsa\"\ncapture_device = \"" + capture_device + "\"\ncapture_channels = 4"));
  EXPECT_TRUE(replace("playback_backend = \"sim\"",
                      "playback_backend = \"alsa\"\nplayback_device = \"" + playback_device + "\""));
  const auto path = dir / "board.toml";
  std::ofstream(path) << board;
  return path.string();
}

ApplianceRun run_visit(const std::string& board, const std::filesystem::path& dir, const std::string& more = "") {
  return run_command(kAppliance + " --board " + board + " --content " + kContent + " --scenario " + kScenarios +
                     "/library-by-buttons.toml --fast --json " + (dir / "report.json").string() + more);
}

TEST(ApplianceAlsa, ASoundDeviceThatIsNotThereIsNamed) {
  const auto dir = scratch_dir("alsa-missing");
  const ApplianceRun r = run_visit(alsa_board(dir, "hw:CARD=NoSuchCard", "null"), dir, " --seconds 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("board.toml: audio.capture_device: hw:CARD=NoSuchCard: snd_pcm_open (capture)"),
            std::string::npos)
      << r.output;
}

TEST(ApplianceAlsa, TheVisitRunsWithMicrophoneAndSpeakerOnAlsa) {
  const auto dir = scratch_dir("alsa-null");
  const ApplianceRun r = run_visit(alsa_board(dir, "null", "null"), dir);
  if (r.exit_code != 0 && r.output.find("snd_pcm_open") != std::string::npos)
    GTEST_SKIP() << "no ALSA null device here: " << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json report = read_json(dir / "report.json");
  EXPECT_TRUE(report["speech"]["ready"].get<bool>()) << report["speech"].dump();  // listening to ALSA
  ASSERT_EQ(report["visits"].size(), 1u);
  EXPECT_EQ(report["visits"][0]["destination"], "library");
  EXPECT_TRUE(report["visits"][0]["completed"].get<bool>());
  EXPECT_EQ(report["heap_allocations_in_ticks"].get<int>(), 0);  // the speaker queues without allocating
  EXPECT_FALSE(std::filesystem::exists(dir / "voice.wav"));      // the voice went to the device
}

}  // namespace
}  // namespace kiosk::testing
