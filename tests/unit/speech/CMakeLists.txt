# Unit tests of speech recognition (runtime/speech: text, grammar, rejection).
kiosk_add_test(speech_test
  SOURCES grammar_test.cpp rejection_test.cpp candidates_test.cpp
  LIBS kiosk_speech kiosk_mapsrc kiosk_map Threads::Threads)
if(TARGET speech_test)
  target_include_directories(speech_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/map)
endif()
