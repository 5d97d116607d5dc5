kiosk_add_fuzz(v4l2_buffer SOURCE fuzz_v4l2_buffer.cpp LIBS kiosk_hal_v4l2_convert SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
