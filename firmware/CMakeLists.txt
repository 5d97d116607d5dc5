# The appliance: kiosk_firmware (boot, board config, content, state machine, loop, scene,
# report) and the guide-appliance program. alloc_counter.cpp (the counting operator new) is
# linked into the program and the appliance tests only, never into a library.
# board.toml on its own, so that its fuzz target needs nothing else.
add_library(kiosk_board_config board_config.cpp)
target_include_directories(kiosk_board_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_board_config PUBLIC kiosk_config kiosk_tracking kiosk_core PRIVATE kiosk_options)
add_library(kiosk_firmware
  content.cpp guide_state_machine.cpp guide_scene.cpp tick_loop.cpp stage_timer.cpp
  visitor_feed.cpp guide_voice.cpp frame_recorder.cpp backends.cpp appliance_boot.cpp appliance_run.cpp report_json.cpp)
target_include_directories(kiosk_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_firmware
  PUBLIC kiosk_board_config kiosk_planner kiosk_voice kiosk_speech kiosk_map kiosk_motion kiosk_render kiosk_image_io kiosk_tracking kiosk_input kiosk_config
         kiosk_clock kiosk_systemd_notify kiosk_hal_sim kiosk_display_offscreen kiosk_audio_alsa Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json kiosk_options)
add_library(kiosk_alloc_counter OBJECT alloc_counter.cpp)
target_link_libraries(kiosk_alloc_counter PRIVATE kiosk_options)
kiosk_add_program(guide-appliance SOURCES main.cpp $<TARGET_OBJECTS:kiosk_alloc_counter> LIBS kiosk_firmware)
kiosk_add_all_subdirectories()
