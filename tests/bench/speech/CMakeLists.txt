# Speech benchmark: the full held-out synthetic set (tools/speech/make_test_set.sh, made once per
# build folder) through the recognizer; accuracy, rejection, real-time factor and end of speech
# -> destination latency as counters; and task success of simulated visitors (BM_TaskSuccess,
# issue 24). Never asserts.
kiosk_add_bench(speech SOURCES speech_bench.cpp LIBS kiosk_speech_eval kiosk_speech kiosk_visitor_sim)
if(TARGET bench_speech)
  add_dependencies(bench_speech listen default_map)
endif()
