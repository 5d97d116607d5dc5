kiosk_add_test(core_test SOURCES spsc_queue_test.cpp LIBS kiosk_core Threads::Threads)
