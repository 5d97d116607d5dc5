kiosk_add_test(blob_test SOURCES blob_test.cpp resident_window_test.cpp LIBS kiosk_blob)
