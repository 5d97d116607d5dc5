# Tracking benchmarks: Tracker::update per 512 x 424 frame, the sim depth camera's render.
kiosk_add_bench(tracking SOURCES tracking_bench.cpp LIBS kiosk_tracking kiosk_hal_sim)
