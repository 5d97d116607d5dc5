#include "hal/audio_alsa/mixdown.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace kiosk::hal {
namespace {

TEST(Mixdown, MeanOfFourChannels) {
  const std::vector<std::int16_t> in = {100, 200, 300, 400, -4, -4, -4, -4};
  std::vector<std::int16_t> out(2);
  mix_mean(in, 4, out);
  EXPECT_EQ(out, (std::vector<std::int16_t>{250, -4}));
}

TEST(Mixdown, MonoPassesThrough) {
  const std::vector<std::int16_t> in = {1, -2, 32767, -32768};
  std::vector<std::int16_t> out(4);
  mix_mean(in, 1, out);
  EXPECT_EQ(out, in);
}

TEST(Mixdown, FullScaleChannelsDoNotOverflow) {
  const std::vector<std::int16_t> in = {32767, 32767, -32768, -32768};
  std::vector<std::int16_t> out(2);
  mix_mean(in, 2, out);
  EXPECT_EQ(out, (std::vector<std::int16_t>{32767, -32768}));
}

TEST(Mixdown, S32FramesBecome16Bit) {
  const std::vector<std::int32_t> in = {0x40000000, 0x40000000, -0x10000, -0x30000};
  std::vector<std::int16_t> out(2);
  mix_mean(in, 2, out);
  EXPECT_EQ(out, (std::vector<std::int16_t>{0x4000, -2}));
}

TEST(Mixdown, DelayAndSumWithZeroDelaysIsTheMean) {
  const std::vector<std::int16_t> in = {10, 30, 50, 70, -10, -30};
  std::vector<std::int16_t> a(3), b(3);
  mix_mean(in, 2, a);
  const std::vector<int> zero = {0, 0};
  mix_delay_and_sum(in, 2, zero, b);
  EXPECT_EQ(a, b);
}

TEST(Mixdown, DelayAndSumAlignsADelayedChannel) {
  // channel 1 hears the same pulse one sample later; delaying channel 0 by 1 lines them up
  const std::vector<std::int16_t> in = {1000, 0, 0, 1000, 0, 0, 0, 0};
  std::vector<std::int16_t> mean(4), aligned(4);
  mix_mean(in, 2, mean);
  const std::vector<int> delays = {1, 0};
  mix_delay_and_sum(in, 2, delays, aligned);
  EXPECT_EQ(mean, (std::vector<std::int16_t>{500, 500, 0, 0}));
  EXPECT_EQ(aligned, (std::vector<std::int16_t>{0, 1000, 0, 0}));
}

}  // namespace
}  // namespace kiosk::hal
