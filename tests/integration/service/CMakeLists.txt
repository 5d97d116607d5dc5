# guide-appliance --self-test on the sim board (build/bin/guide-appliance on the default
# content): a visitor and microphone audio give every part ok with the measured numbers; a board
# without its depth camera, with a silent microphone and no speaker gives failed / absent.
kiosk_add_test(service_self_test
  SOURCES self_test_test.cpp
  LIBS kiosk_core nlohmann_json::nlohmann_json
  LABELS integration)
if(TARGET service_self_test)
  add_dependencies(service_self_test guide-appliance default_motion default_map)
  set_tests_properties(service_self_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
endif()
