#include "firmware/board/board_alsa.hpp"

#include "firmware/board/voice_rate.hpp"
#include "hal/audio_alsa/audio_alsa.hpp"

namespace kiosk::firmware {

Status open_alsa_audio(Board& board) {
  const BoardConfig& b = board.config;
  if (b.audio_capture_backend == "alsa") {
    auto mic = hal::AlsaCapture::open({b.audio_capture_device, b.audio_capture_channels});
    if (!mic) return make_error(b.source.string() + ": audio.capture_device: " + mic.error().message);
    board.microphone = std::move(*mic);
  }
  if (b.audio_playback_backend == "alsa") {
    auto speaker = hal::open_alsa_playback({b.audio_playback_device, kVoiceRateHz});
    if (!speaker) return make_error(b.source.string() + ": audio.playback_device: " + speaker.error().message);
    board.speaker = std::move(*speaker);
  }
  return {};
}

}  // namespace kiosk::firmware
