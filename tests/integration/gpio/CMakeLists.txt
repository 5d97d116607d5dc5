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
  LIBS kiosk_hal_gpio kiosk_input kiosk_test_fake_gpiochip LABELS integration)
# In the asan preset the sanitizer runtime is not first in the preload list; it works anyway.
set_tests_properties(gpio_integration_test PROPERTIES ENVIRONMENT
  "LD_PRELOAD=libumockdev-preload.so.0;ASAN_OPTIONS=verify_asan_link_order=0")
