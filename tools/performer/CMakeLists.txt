# tools/performer: the synthetic guide capture session (default content) and the dataset check.
if(KIOSK_FUZZ)
  return()
endif()
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(kiosk_performer
  body.cpp stepping.cpp script.cpp pose.cpp take_writer.cpp session.cpp
  joint_limits.cpp joint_speed.cpp check.cpp view_check.cpp sheet.cpp)
target_link_libraries(kiosk_performer
  PUBLIC kiosk_eval kiosk_dataset kiosk_capture kiosk_skeleton kiosk_core nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CAIRO Threads::Threads kiosk_options)

kiosk_add_program(performer SOURCES main.cpp LIBS kiosk_performer kiosk_cli)
