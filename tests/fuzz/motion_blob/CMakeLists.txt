# The motion blob through the container reader and MotionDatabase's validation.
kiosk_add_fuzz(motion_blob SOURCE fuzz_motion_blob.cpp LIBS kiosk_motion SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
