# The whole appliance on the sim board (build/bin/guide-appliance on the default content):
# the main scenario's visit (states, the route's legs traced, tracking against the script, no
# heap allocation in ticks), the systemd notify contract on a socket the test binds, and the
# refusals of malformed board and scenario files; the sim board with its audio on ALSA; the other
# shipped scenarios (leaving mid-explanation, a new choice, nobody choosing, two people).
kiosk_add_test(appliance_test
  SOURCES appliance_visit_test.cpp appliance_notify_test.cpp appliance_errors_test.cpp appliance_speech_test.cpp
          appliance_alsa_test.cpp appliance_scenarios_test.cpp appliance_service_test.cpp
  LIBS kiosk_core nlohmann_json::nlohmann_json
  LABELS integration)
if(TARGET appliance_test)
  add_dependencies(appliance_test guide-appliance default_motion default_map default_character)
  set_tests_properties(appliance_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
endif()
