// The rate every speaker is opened at: espeak-ng's, so the guide's voice plays unresampled.
#pragma once

namespace kiosk::firmware {

inline constexpr int kVoiceRateHz = 22050;

}  // namespace kiosk::firmware
