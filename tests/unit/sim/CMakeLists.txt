# Unit tests of the sim board (hal/sim): scenario parsing and its errors, input edges with
# chatter, audio in and out; and of runtime/core/wav, which the sim audio uses.
kiosk_add_test(sim_test
  SOURCES wav_test.cpp scenario_test.cpp sim_input_lines_test.cpp sim_audio_test.cpp sim_depth_source_test.cpp
  LIBS kiosk_hal_sim kiosk_core)
