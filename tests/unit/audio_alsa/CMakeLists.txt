# hal/audio_alsa: the mixdown's pure functions, and playback into ALSA's "null" device when the
# machine has one.
kiosk_add_test(audio_alsa_test SOURCES mixdown_test.cpp alsa_null_test.cpp LIBS kiosk_audio_alsa Threads::Threads)
