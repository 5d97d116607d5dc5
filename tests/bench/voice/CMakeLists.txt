# The guide's voice: synthesis time of one leg's sentence and of a whole route's legs, with the
# real-time factor (synthesis time / audio duration). Never asserts timings.
kiosk_add_bench(voice
  SOURCES voice_bench.cpp
  LIBS kiosk_voice)
