# hal/gpio through the real libgpiod 1.6 against an emulated gpiochip (fake_gpiochip.*: umockdev
# answering the GPIO v1 ioctls). The tests run with umockdev's preload library, as
# umockdev-wrapper would start them.
if(KIOSK_FUZZ)
  return()
endif()
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET GLOBAL umockdev-1.0)

add_library(kiosk_test_fake_gpiochip STATIC fake_gpiochip.cpp)
target_include_directories(kiosk_test_fake_gpiochip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_test_fake_gpiochip PUBLIC PkgConfig::UMOCKDEV PRIVATE kiosk_options)

kiosk_add_test(gpio_integration_test SOURCES gpio_lines_test.cpp gpio_no_allocation_test.cpp
  LIBS kiosk_hal_gpio kiosk_input kiosk_test_fake_gpiochip kiosk_alloc_counter LABELS integration)
# In the asan preset the sanitizer runtime is not first in the preload list; it works anyway.
set_tests_properties(gpio_integration_test PROPERTIES ENVIRONMENT
  "LD_PRELOAD=libumockdev-preload.so.0;ASAN_OPTIONS=verify_asan_link_order=0")

# The whole appliance on a board whose buttons, presence sensor and lamps are on the emulated
# chip: guide-appliance's main (renamed) in a process holding the chip, driven by the main
# scenario's presses (appliance_on_fake_gpio.cpp).
set_source_files_properties(${PROJECT_SOURCE_DIR}/firmware/main.cpp DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  PROPERTIES COMPILE_DEFINITIONS main=guide_appliance_main)
kiosk_add_program(appliance-on-fake-gpio
  SOURCES appliance_on_fake_gpio.cpp ${PROJECT_SOURCE_DIR}/firmware/main.cpp $<TARGET_OBJECTS:kiosk_alloc_counter>
  LIBS kiosk_firmware kiosk_cli kiosk_test_fake_gpiochip)
kiosk_add_test(gpio_appliance_test SOURCES appliance_gpio_test.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(gpio_appliance_test appliance-on-fake-gpio default_motion default_map)
set_tests_properties(gpio_appliance_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
