# evaluate with several capture sets (issue 22): blobs given twice, and one performer seed built
# by evaluate itself (3 takes, so that it stays short), on the default map.
kiosk_add_test(evaluate_sets_test SOURCES evaluate_sets_test.cpp ../../../tools/evaluate/capture_sets.cpp
  LIBS kiosk_core nlohmann_json::nlohmann_json LABELS integration)
if(TARGET evaluate_sets_test)
  target_include_directories(evaluate_sets_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/evaluate)
  add_dependencies(evaluate_sets_test evaluate performer mgc default_motion default_map)
endif()
