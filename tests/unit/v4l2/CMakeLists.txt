# hal/v4l2 against FakeV4l2Io (an in-memory capture node behind the syscall seam): every error
# path of open and streaming, the conversion, no allocation per frame.
if(KIOSK_FUZZ)
  return()
endif()
add_library(kiosk_test_fake_v4l2 STATIC fake_v4l2_io.cpp)
target_include_directories(kiosk_test_fake_v4l2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_test_fake_v4l2 PUBLIC kiosk_hal_v4l2 PRIVATE kiosk_options)

kiosk_add_test(v4l2_test SOURCES depth_convert_test.cpp v4l2_depth_source_test.cpp v4l2_no_allocation_test.cpp
  LIBS kiosk_hal_v4l2 kiosk_test_fake_v4l2 kiosk_alloc_counter)
