# Speech recognition end to end: a reduced held-out test set is synthesised at test time
# (tools/speech/make_test_set.sh: espeak-ng + sox) into the build folder, then the recognizer
# must clear floors well under issue 9's targets; listen's JSON; the worker thread's gating.
find_package(nlohmann_json REQUIRED)
kiosk_add_test(speech_recognition_test SOURCES speech_recognition_test.cpp
  LIBS kiosk_speech_eval kiosk_speech kiosk_workers nlohmann_json::nlohmann_json Threads::Threads LABELS integration)
if(TARGET speech_recognition_test)
  add_dependencies(speech_recognition_test listen default_map)
  set_tests_properties(speech_recognition_test PROPERTIES TIMEOUT 300)
endif()
