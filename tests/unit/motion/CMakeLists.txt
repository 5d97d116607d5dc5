kiosk_add_test(motion_unit_test SOURCES motion_database_test.cpp LIBS kiosk_motion kiosk_mgc LABELS unit)
