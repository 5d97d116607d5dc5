kiosk_add_test(skeleton_test SOURCES skeleton_test.cpp clip_test.cpp LIBS kiosk_skeleton LABELS unit)
