// Mixing a multichannel capture down to the mono stream hal::AudioSource delivers. Pure
// functions over interleaved frames (unit-tested without a sound card).
//
// mix_mean: the plain average of the channels: what AlsaCapture uses.
// mix_delay_and_sum: each channel shifted by its own whole-sample delay before averaging; with
// delays that point the array at the talker, speech adds up coherently and uncorrelated noise
// does not (up to +6 dB for 4 channels). Not used by the capture yet: the Kinect v2's array
// geometry and channel order are undocumented (kinect2-protocol.md section 5), so the delays
// have to be measured on the box first, and at 16 kHz a visitor 1-2 m in front of a ~22 cm
// array is nearly broadside (delays of 0-1 samples), where the mean loses little. With all
// delays 0 it equals mix_mean.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace kiosk::hal {

// Interleaved 16-bit frames -> mono; out.size() frames are written (out.size() * channels in).
void mix_mean(std::span<const std::int16_t> interleaved, int channels, std::span<std::int16_t> out);

// Interleaved 32-bit frames (S32_LE, the Kinect's native format) -> 16-bit mono.
void mix_mean(std::span<const std::int32_t> interleaved, int channels, std::span<std::int16_t> out);

// Delay-and-sum: out[i] = mean over c of in[i - delay_samples[c]][c], samples before the start
// of the block read as 0 (a streaming caller keeps max(delay) frames of history in front).
void mix_delay_and_sum(std::span<const std::int16_t> interleaved, int channels, std::span<const int> delay_samples,
                       std::span<std::int16_t> out);

}  // namespace kiosk::hal
