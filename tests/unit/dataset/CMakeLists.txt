kiosk_add_test(dataset_test SOURCES dataset_test.cpp take_test.cpp LIBS kiosk_dataset LABELS unit)
