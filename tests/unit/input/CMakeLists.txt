kiosk_add_test(input_test SOURCES debouncer_test.cpp LIBS kiosk_input)
