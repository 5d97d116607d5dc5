# Unit tests of runtime/audio: the echo canceller on a synthetic echo path (ERLE, double talk).
kiosk_add_test(audio_test SOURCES echo_canceller_test.cpp LIBS kiosk_audio)
