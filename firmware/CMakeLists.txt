# The appliance: kiosk_firmware and the guide-appliance program. Four parts, one folder each:
# board/ (board.toml and the HAL backends it names: the one wiring point), guide/ (the
# behaviour over the content), workers/ (the depth and speech threads feeding the tick),
# report/ (what a run did), with loop/ (the fixed period, stage timing, allocation counting).
# alloc_counter.cpp (the counting operator new) is linked into the program and the appliance
# tests only, never into a library.

# Content updates (update/): kiosk_update and kiosk-update, on runtime/ only.
add_subdirectory(update)

# board.toml on its own, so that its fuzz target needs nothing else.
add_library(kiosk_board_config board/board_config.cpp)
target_include_directories(kiosk_board_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_board_config PUBLIC kiosk_config kiosk_tracking kiosk_core kiosk_display_kms_logic PRIVATE kiosk_options)

# calibration.toml on its own (config, the homography solve, the durable save), so that its fuzz
# target and the tests need nothing else of the firmware.
add_library(kiosk_calibration_file calibration/calibration_file.cpp calibration/calibration_store.cpp)
target_include_directories(kiosk_calibration_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_calibration_file PUBLIC kiosk_config kiosk_render kiosk_update kiosk_core PRIVATE kiosk_options)

# The worker threads that feed the tick: depth -> tracker, microphone -> recogniser.
add_library(kiosk_workers workers/visitor_feed.cpp workers/speech_worker.cpp workers/speech_service.cpp)
target_include_directories(kiosk_workers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_workers PUBLIC kiosk_hal kiosk_tracking kiosk_speech kiosk_map kiosk_core Threads::Threads
  PRIVATE kiosk_options)

# service/: the appliance as a service — the event log (journal through libsystemd, or stderr),
# STATUS=, the blobs' versions, --check-config, the system paths.
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(kiosk_firmware
  board/board_open.cpp board/board_sim.cpp board/board_alsa.cpp board/board_gpio.cpp board/board_v4l2.cpp board/board_kms.cpp board/board_kinect2.cpp
  guide/content.cpp guide/guide.cpp guide/button_panel.cpp guide/guide_state_machine.cpp guide/guide_scene.cpp
  guide/guide_voice.cpp guide/lamps.cpp guide/guide_build.cpp guide/character_choice.cpp
  report/report_recorder.cpp report/report_json.cpp report/frame_recorder.cpp
  loop/tick_loop.cpp loop/stage_timer.cpp
  service/content_versions.cpp service/log_catalog.cpp service/log_sink.cpp service/event_logger.cpp
  service/log_observer.cpp service/service_status.cpp service/system_paths.cpp service/check_config.cpp service/version_text.cpp
  service/self_test.cpp service/self_test_parts.cpp service/self_test_report.cpp
  calibration/calibration_session.cpp calibration/calibration_buttons.cpp
  calibration/calibration_mode.cpp
  appliance_boot.cpp appliance_run.cpp appliance_update.cpp)
target_include_directories(kiosk_firmware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_firmware
  PUBLIC kiosk_board_config kiosk_calibration_file kiosk_workers kiosk_eval kiosk_planner kiosk_voice kiosk_speech kiosk_map kiosk_motion kiosk_render
         kiosk_image_io kiosk_tracking kiosk_input kiosk_config kiosk_hal
         kiosk_clock kiosk_systemd_notify kiosk_hal_sim kiosk_display_offscreen kiosk_hal_display_kms kiosk_audio_alsa
         kiosk_hal_gpio kiosk_hal_v4l2 kiosk_hal_kinect2 kiosk_update Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::LIBSYSTEMD kiosk_options)
target_compile_definitions(kiosk_firmware PRIVATE KIOSK_FIRMWARE_VERSION="${PROJECT_VERSION}")
add_library(kiosk_alloc_counter OBJECT loop/alloc_counter.cpp)
# Linked by programs and tests (LIBS kiosk_alloc_counter): its objects go into the executable.
target_include_directories(kiosk_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_alloc_counter PRIVATE kiosk_options)
kiosk_add_program(guide-appliance SOURCES main.cpp $<TARGET_OBJECTS:kiosk_alloc_counter> LIBS kiosk_firmware kiosk_cli)
