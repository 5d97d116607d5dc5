# Integration tests of hal/kinect2 against an emulated Kinect v2 (umockdev, in this process)
# through the real libusb-1.0: enumeration, the open and start sequences, every command, the
# stream at 30 fps decoded against the scene, and each fault of issue 17. The test binary
# re-executes itself under umockdev-wrapper.
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0)

add_library(kiosk_kinect2_emulator STATIC emulated_kinect.cpp)
target_link_libraries(kiosk_kinect2_emulator PUBLIC kiosk_hal_kinect2_core PkgConfig::UMOCKDEV PRIVATE kiosk_options)
target_include_directories(kiosk_kinect2_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

kiosk_add_test(kinect2_integration_test
  SOURCES kinect2_device_test.cpp kinect2_stream_test.cpp kinect2_fault_test.cpp kinect2_outage_test.cpp
          kinect2_preload.cpp
  LIBS kiosk_hal_kinect2 kiosk_kinect2_emulator kiosk_hal_sim
  LABELS integration)

kiosk_add_test(kinect2_timing_test
  SOURCES kinect2_timing_test.cpp kinect2_preload.cpp
  LIBS kiosk_hal_kinect2 kiosk_kinect2_emulator kiosk_hal_sim
  LABELS slow)

# Its own binary: it links the counting operator new.
kiosk_add_test(kinect2_allocation_test
  SOURCES kinect2_allocation_test.cpp kinect2_preload.cpp
  LIBS kiosk_hal_kinect2 kiosk_kinect2_emulator kiosk_hal_sim kiosk_alloc_counter
  LABELS integration)

# kinect2-probe: a synthetic recording replayed (decode + track offline), as text and JSON.
add_test(NAME kinect2_probe_replay_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/probe_replay_test.sh $<TARGET_FILE:kinect2-probe>)
set_tests_properties(kinect2_probe_replay_test PROPERTIES LABELS integration)

# The appliance's main visit with its depth from the emulated Kinect (real time, ~45 s at load ~12).
kiosk_add_test(kinect2_appliance_test
  SOURCES kinect2_appliance_test.cpp kinect2_preload.cpp $<TARGET_OBJECTS:kiosk_alloc_counter>
  LIBS kiosk_firmware kiosk_hal_kinect2 kiosk_kinect2_emulator kiosk_hal_sim
  LABELS slow)
if(TARGET kinect2_appliance_test)
  add_dependencies(kinect2_appliance_test default_motion default_map)
  set_tests_properties(kinect2_appliance_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
endif()
