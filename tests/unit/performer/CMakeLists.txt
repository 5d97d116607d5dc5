kiosk_add_test(performer_test SOURCES pose_test.cpp timing_test.cpp take_writer_test.cpp LIBS kiosk_performer LABELS unit)
