# kiosk_audio_alsa: hal::AudioSource (capture, multichannel mixed down to 16 kHz mono) and
# hal::AudioSink (playback) over ALSA. The mixdown is its own small library (pure functions),
# used by tools that read multichannel WAV files too.
add_library(kiosk_audio_alsa_mixdown mixdown.cpp)
target_link_libraries(kiosk_audio_alsa_mixdown PUBLIC kiosk_hal PRIVATE kiosk_options)

add_library(kiosk_audio_alsa alsa_capture.cpp alsa_playback.cpp)
target_link_libraries(kiosk_audio_alsa PUBLIC kiosk_hal kiosk_core kiosk_audio_alsa_mixdown Threads::Threads
  PRIVATE PkgConfig::ALSA kiosk_options)
