# Unit tests of the guide's voice (runtime/voice): espeak-ng synthesis into utterances, word
# timings, the mouth curve, the spoken prefix, the shown -> spoken text, the engine across threads.
kiosk_add_test(voice_test
  SOURCES synth_test.cpp utterance_test.cpp spoken_text_test.cpp
  LIBS kiosk_voice)
