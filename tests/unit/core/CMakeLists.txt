# runtime/core: the lock-free SPSC queue; strict numbers; the file reader (folders, devices, FIFOs,
# limits), staged outputs and folder swap; truncated WAVs; programs run without a shell.
kiosk_add_test(core_test SOURCES spsc_queue_test.cpp spsc_queue_threads_test.cpp number_text_test.cpp file_io_test.cpp LIBS kiosk_core Threads::Threads)
