# Fuzz target: the kinect2-probe record file reader (and replaying its packets).
kiosk_add_fuzz(kinect2_record SOURCE fuzz_kinect2_record.cpp LIBS kiosk_hal_kinect2_core SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
