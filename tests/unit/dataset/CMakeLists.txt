kiosk_add_test(dataset_test SOURCES dataset_test.cpp take_test.cpp same_skeleton_test.cpp LIBS kiosk_dataset LABELS unit)
