kiosk_add_test(blobtool_test SOURCES blobtool_test.cpp LIBS kiosk_blob nlohmann_json::nlohmann_json LABELS integration)
if(TARGET blobtool_test)
  add_dependencies(blobtool_test blobtool default_map default_motion)
endif()
