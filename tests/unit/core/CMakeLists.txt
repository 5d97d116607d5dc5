# runtime/core: the lock-free SPSC queue (capacity rules; one producer and one consumer thread).
kiosk_add_test(core_test SOURCES spsc_queue_test.cpp spsc_queue_threads_test.cpp LIBS kiosk_core Threads::Threads)
