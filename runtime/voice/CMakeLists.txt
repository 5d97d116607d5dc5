# kiosk_voice: the guide's voice. Sentences synthesised ahead of time with espeak-ng (one
# process-wide engine) into plain utterances: PCM, word timings, a mouth-openness curve; and
# the allocation-free lookups a tick makes (mouth openness, spoken prefix of the subtitle).
add_library(kiosk_voice
  utterance.cpp
  mouth_curve.cpp
  spoken_text.cpp
  espeak_engine.cpp
  voice_synth.cpp)
target_link_libraries(kiosk_voice
  PUBLIC kiosk_map kiosk_core
  PRIVATE PkgConfig::ESPEAK Threads::Threads kiosk_options)
