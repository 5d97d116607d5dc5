// guide-appliance --self-test on the sim board: what the report says per part must be what the
// scenario fed in (the microphone's WAV, the visitor's position, a press) and what the program
// really did (frames shown, the tone in the sim speaker's recording).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "../appliance/run_appliance.hpp"
#include "core/wav.hpp"

namespace {

using kiosk::testing::kAppliance;
using kiosk::testing::kContent;
using kiosk::testing::kSimBoard;

// RMS of samples [from_s, to_s) in dBFS (20 log10 of RMS / 32768; -inf when all are 0).
double rms_dbfs(const kiosk::WavData& w, double from_s, double to_s) {
  const auto a = static_cast<std::size_t>(from_s * w.sample_rate);
  const auto b = std::min(w.samples.size(), static_cast<std::size_t>(to_s * w.sample_rate));
  double sum = 0;
  for (std::size_t i = a; i < b; ++i) sum += static_cast<double>(w.samples[i]) * w.samples[i];
  return b > a && sum > 0 ? 20 * std::log10(std::sqrt(sum / static_cast<double>(b - a)) / 32768.0) : -HUGE_VAL;
}

int zero_crossings(const kiosk::WavData& w, double from_s, double to_s) {
  int n = 0;
  for (auto i = static_cast<std::size_t>(from_s * w.sample_rate) + 1;
       i < static_cast<std::size_t>(to_s * w.sample_rate); ++i)
    n += (w.samples[i - 1] < 0) != (w.samples[i] < 0);
  return n;
}

// A 440 Hz sine for 3 s at `peak` of full scale, 16 kHz mono: what the sim microphone hears.
void write_sine(const std::filesystem::path& file, double peak) {
  std::vector<std::int16_t> s(3 * 16000);
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = static_cast<std::int16_t>(std::lround(peak * 32767 * std::sin(2 * std::numbers::pi * 440 * i / 16000.0)));
  ASSERT_TRUE(kiosk::write_wav_atomic(file.string(), 16000, 1, s));
}

void write_text(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

kiosk::testing::ApplianceRun self_test(const std::string& board, const std::filesystem::path& dir,
                                       const std::string& more = "") {
  return kiosk::testing::run_command(kAppliance + " --self-test --fast --board " + board + " --content " + kContent +
                                     " --scenario " + (dir / "scenario.toml").string() + " --json " +
                                     (dir / "report.json").string() + more);
}

TEST(SelfTest, EveryPartOfTheSimBoardWorksAndMeasuresWhatTheScenarioFeeds) {
  const auto dir = kiosk::testing::scratch_dir("self-test-visit");
  write_sine(dir / "mic.wav", 0.2);
  // The visitor walks in once the room is learnt and stands at (0.9, 1.3); a press of select.
  write_text(dir / "scenario.toml", R"([scenario]
name = "self-test"
duration_s = 10
[[person]]
name = "visitor"
path = [ { at_s = 0.8, x = 2.6, z = 2.3 }, { at_s = 2.2, x = 0.9, z = 1.3 }, { at_s = 9.0, x = 0.9, z = 1.3 } ]
[[audio]]
at_s = 0.5
wav = "mic.wav"
[[press]]
at_s = 2.5
line = "select"
chatter = 2
)");
  const auto run = self_test(kSimBoard, dir, " --frames-out " + (dir / "out").string() + " --frame-every 40");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("display     ok"), std::string::npos) << run.output;
  const auto report = kiosk::testing::read_json(dir / "report.json");
  ASSERT_TRUE(report.is_object()) << run.output;
  EXPECT_TRUE(report["self_test"]["ok"].get<bool>());
  const auto& parts = report["parts"];
  for (const char* part : {"display", "speaker", "microphone", "depth", "buttons"})
    EXPECT_EQ(parts[part]["result"], "ok") << part << ": " << parts[part]["detail"];

  // The pattern was on the wall the whole window (30 fps for 4 s), every frame shown.
  EXPECT_GE(parts["display"]["frames_shown"].get<int>(), 100);
  EXPECT_EQ(parts["display"]["frames_shown"], parts["display"]["frames_presented"]);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frame_00000.png"));

  // The tone is in the sim speaker's recording: 1 kHz for 1 s at the level the report says, then silence.
  auto voice = kiosk::read_wav((dir / "out" / "voice.wav").string());
  ASSERT_TRUE(voice) << voice.error().message;
  const double tone_dbfs = parts["speaker"]["tone_rms_dbfs"].get<double>();
  EXPECT_NEAR(rms_dbfs(*voice, 0.05, 0.95), tone_dbfs, 0.5);
  EXPECT_GT(tone_dbfs, -20.0);
  EXPECT_NEAR(zero_crossings(*voice, 0.1, 0.9), 2 * 1000 * 0.8, 4);
  EXPECT_LT(rms_dbfs(*voice, 1.05, 2.0), -80.0);

  // The microphone's level is the fed WAV's (its RMS over the same window), within 1 dB.
  auto fed = kiosk::read_wav((dir / "mic.wav").string());
  ASSERT_TRUE(fed);
  const double fed_dbfs = rms_dbfs(*fed, 1.25 - 0.5, 2.25 - 0.5);  // the clip starts at 0.5 s
  EXPECT_NEAR(parts["microphone"]["rms_dbfs"].get<double>(), fed_dbfs, 1.0);
  EXPECT_NEAR(parts["microphone"]["peak_dbfs"].get<double>(), 20 * std::log10(0.2), 0.5);
  EXPECT_NEAR(parts["microphone"]["seconds"].get<double>(), 1.0, 0.01);

  // The nearest person is the visitor, where the script stands them.
  const auto& person = parts["depth"]["person"];
  ASSERT_TRUE(person.is_object()) << parts["depth"]["detail"];
  EXPECT_NEAR(person["x_m"].get<double>(), 0.9, 0.12);
  EXPECT_NEAR(person["z_m"].get<double>(), 1.3, 0.12);
  EXPECT_TRUE(person["in_zone"].get<bool>());
  EXPECT_GT(parts["depth"]["frames"].get<int>(), 100);

  // The press (with its chatter) is on the select line, and nothing else moved.
  const auto& changed = parts["buttons"]["changed"];
  ASSERT_EQ(changed.size(), 1u) << changed;
  EXPECT_GE(changed["select"].get<int>(), 2);
}

TEST(SelfTest, AMissingDepthCameraAndASilentMicrophoneFailAndNoSpeakerIsAbsent) {
  const auto dir = kiosk::testing::scratch_dir("self-test-broken");
  // The depth camera is a V4L2 node that is not there; the microphone hears digital silence.
  write_text(dir / "board.toml", R"([board]
name = "broken"
[display]
backend = "offscreen"
width_px = 480
height_px = 270
[input]
backend = "sim"
[[input.line]]
name = "select"
[depth]
backend = "v4l2"
device = ")" + (dir / "no-such-video").string() +
                                     R"("
[audio]
capture_backend = "sim"
playback_backend = "none"
)");
  write_text(dir / "scenario.toml", "[scenario]\nname = \"silent\"\nduration_s = 10\nnoise_floor_dbfs = -140\n");
  const auto run = self_test((dir / "board.toml").string(), dir);
  ASSERT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("self-test: FAILED"), std::string::npos) << run.output;
  const auto report = kiosk::testing::read_json(dir / "report.json");
  ASSERT_TRUE(report.is_object()) << run.output;
  EXPECT_FALSE(report["self_test"]["ok"].get<bool>());
  const auto& parts = report["parts"];
  EXPECT_EQ(parts["display"]["result"], "ok");
  EXPECT_GT(parts["display"]["frames_shown"].get<int>(), 0);
  EXPECT_EQ(parts["buttons"]["result"], "ok");
  EXPECT_EQ(parts["speaker"]["result"], "absent");
  EXPECT_NE(parts["speaker"]["detail"].get<std::string>().find("audio.playback_backend"), std::string::npos);
  EXPECT_EQ(parts["depth"]["result"], "failed");
  EXPECT_NE(parts["depth"]["detail"].get<std::string>().find("no-such-video"), std::string::npos)
      << parts["depth"]["detail"];
  EXPECT_EQ(parts["microphone"]["result"], "failed");
  EXPECT_NE(parts["microphone"]["detail"].get<std::string>().find("silent"), std::string::npos)
      << parts["microphone"]["detail"];
  EXPECT_TRUE(parts["microphone"]["rms_dbfs"].is_null());  // -inf: every sample 0
}

TEST(SelfTestNobodyThere, AbsentPartsDoNotFailTheTestAndAnEmptyRoomIsNobodySeen) {
  const auto dir = kiosk::testing::scratch_dir("self-test-absent");
  write_text(dir / "board.toml", R"([board]
name = "buttons-only"
[display]
backend = "offscreen"
width_px = 480
height_px = 270
[input]
backend = "sim"
[[input.line]]
name = "select"
[depth]
backend = "sim"
[audio]
capture_backend = "none"
playback_backend = "none"
)");
  write_text(dir / "scenario.toml", "[scenario]\nname = \"empty room\"\nduration_s = 10\n");
  const auto run = self_test((dir / "board.toml").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = kiosk::testing::read_json(dir / "report.json");
  ASSERT_TRUE(report.is_object()) << run.output;
  const auto& parts = report["parts"];
  EXPECT_EQ(parts["microphone"]["result"], "absent");
  EXPECT_EQ(parts["speaker"]["result"], "absent");
  EXPECT_EQ(parts["depth"]["result"], "ok");
  EXPECT_TRUE(parts["depth"]["person"].is_null());
  EXPECT_NE(parts["depth"]["detail"].get<std::string>().find("nobody seen"), std::string::npos);
  EXPECT_TRUE(parts["buttons"]["changed"].empty());
}

}  // namespace
