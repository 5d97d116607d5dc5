# Unit tests of speech recognition (runtime/speech: text, grammar, rejection), the SPSC queue
# (runtime/core/spsc_queue.hpp) and the ALSA backend's pure parts (hal/audio_alsa: mixdown;
# playback into ALSA's "null" device when the machine has one).
kiosk_add_test(speech_test
  SOURCES grammar_test.cpp rejection_test.cpp spsc_queue_test.cpp mixdown_test.cpp alsa_null_test.cpp
  LIBS kiosk_speech kiosk_audio_alsa kiosk_mapsrc kiosk_map Threads::Threads)
if(TARGET speech_test)
  target_include_directories(speech_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/map)
endif()
