# Fuzz target: frame assembly and decoding from an iso packet stream described by the input.
kiosk_add_fuzz(kinect2_frame SOURCE fuzz_kinect2_frame.cpp LIBS kiosk_hal_kinect2_core SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
