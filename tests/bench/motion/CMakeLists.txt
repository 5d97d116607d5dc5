kiosk_add_bench(motion SOURCES motion_bench.cpp LIBS kiosk_motion)
