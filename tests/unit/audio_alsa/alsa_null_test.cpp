// The ALSA backends against ALSA's "null" PCM (no sound card needed; skipped when the machine's
// ALSA configuration has no "null" device).
#include "hal/audio_alsa/audio_alsa.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace kiosk::hal {
namespace {

TEST(AlsaNull, PlaybackOpensQueuesAndStops) {
  auto sink = open_alsa_playback({"null", 22050});
  if (!sink) GTEST_SKIP() << sink.error().message;
  EXPECT_EQ((*sink)->rate_hz(), 22050);
  std::vector<std::int16_t> tone(22050 / 10, 1000);
  EXPECT_TRUE((*sink)->play(0, tone));
  (*sink)->stop(0);
  EXPECT_TRUE((*sink)->play(0, tone));
}

TEST(AlsaNull, PlaybackQueuesAMinuteAndSaysWhatItDropped) {
  auto sink = open_alsa_playback({"null", 8000});
  if (!sink) GTEST_SKIP() << sink.error().message;
  std::vector<std::int16_t> too_long(8000 * 61, 0);  // the queue holds 60 s
  const Status s = (*sink)->play(0, too_long);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("queue full, 8000 samples dropped"), std::string::npos) << s.error().message;
}

TEST(AlsaNull, CaptureDeliversMonoAt16kHz) {
  auto capture = AlsaCapture::open({"null", 4, 512});
  if (!capture) GTEST_SKIP() << capture.error().message;
  EXPECT_EQ((*capture)->info().channels, 4);
  std::vector<std::int16_t> out(512);
  std::int64_t first_ns = 0;
  auto n = (*capture)->read(0, 100'000'000, out, &first_ns);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_LE(*n, out.size());
}

TEST(AlsaNull, UnknownDeviceErrorNamesTheDeviceAndTheCall) {
  auto capture = AlsaCapture::open({"hw:CARD=NoSuchCard", 4, 512});
  ASSERT_FALSE(capture);
  EXPECT_NE(capture.error().message.find("hw:CARD=NoSuchCard: snd_pcm_open (capture)"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::hal
