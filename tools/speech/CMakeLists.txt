# kiosk_speech_eval: offline helpers around the recognizer (a recording as the box hears it, the
# synthetic test set's manifest and its scores), shared by listen, speech_eval, the integration
# test and the benchmark. make_test_set.sh writes the test set (espeak-ng + sox).
add_library(kiosk_speech_eval recording.cpp test_set.cpp)
target_include_directories(kiosk_speech_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_speech_eval PUBLIC kiosk_speech kiosk_audio_alsa_mixdown kiosk_core)
kiosk_add_program(speech_eval SOURCES speech_eval.cpp LIBS kiosk_cli kiosk_speech_eval)
