# Task success of spoken requests (issue 24): simulated visitors (espeak-ng voices, accents,
# speeds, noise, the guide's echo) ask, answer the screen and are guided, through the real
# recognizer, echo canceller and state machine. kiosk_visitor_sim is shared with bench_speech
# (the full sweep); the test runs a reduced set and checks floors; speech_task_held_sweep (label sweep) the
# seven held-out voices at every destination.
if(KIOSK_FUZZ)
  return()
endif()
add_library(kiosk_visitor_sim STATIC visitor_sim.cpp)
target_include_directories(kiosk_visitor_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/unit/audio)
target_link_libraries(kiosk_visitor_sim PUBLIC kiosk_speech kiosk_audio kiosk_voice kiosk_firmware kiosk_options)
kiosk_add_test(speech_task_test SOURCES speech_task_test.cpp LIBS kiosk_visitor_sim kiosk_map LABELS integration)
if(TARGET speech_task_test)
  add_dependencies(speech_task_test default_map)
  set_tests_properties(speech_task_test PROPERTIES TIMEOUT 300)
  # The whole held-out sweep (seven voices x every destination, 154 visits; about 15 min on
  # the shared machine): the same assertions, label `sweep`, which ./dev test leaves out (it alone
  # would take half the suite's budget); run it with `ctest --test-dir build -L sweep`.
  add_test(NAME speech_task_held_sweep COMMAND speech_task_test)
  set_tests_properties(speech_task_held_sweep PROPERTIES LABELS sweep TIMEOUT 2400 ENVIRONMENT "SIM_HELD=1;SIM_ALL=1")
endif()
