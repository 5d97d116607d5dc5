# Runs build/bin/bvhinfo on real and malformed files and parses its JSON.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3 REQUIRED)
endif()
kiosk_add_test(bvhinfo_test SOURCES bvhinfo_test.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
if(TARGET bvhinfo_test)
  add_dependencies(bvhinfo_test bvhinfo)
endif()
