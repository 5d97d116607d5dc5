# V4L2 depth: dequeue + convert + hand-over per 640 x 480 Z16 frame (target <= 1 ms), against
# the in-memory capture node of tests/unit/v4l2.
kiosk_add_bench(v4l2 SOURCES v4l2_bench.cpp LIBS kiosk_hal_v4l2 kiosk_test_fake_v4l2)
