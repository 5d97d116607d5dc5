# Unit tests of the sim board (hal/sim): scenario parsing and its errors, input edges with
# chatter, audio in and out; and of runtime/core/wav, which the sim audio uses.
kiosk_add_test(sim_test
  SOURCES wav_test.cpp
  LIBS kiosk_core)
