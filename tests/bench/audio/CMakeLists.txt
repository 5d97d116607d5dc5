# Audio DSP benchmark: the echo canceller's CPU share of one core at 16 kHz (issue 24: <= 10 %).
kiosk_add_bench(audio SOURCES echo_canceller_bench.cpp LIBS kiosk_audio)
if(TARGET bench_audio)
  target_include_directories(bench_audio PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/audio)
endif()
