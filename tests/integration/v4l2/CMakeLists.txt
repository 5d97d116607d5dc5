# hal/v4l2 on a real kernel: vivid streaming Y16 (the VM harness loads the module; elsewhere the
# test finds no vivid node and skips).
kiosk_add_test(v4l2_vivid_test SOURCES vivid_capture_test.cpp LIBS kiosk_hal_v4l2 kiosk_tracking kiosk_test_fake_v4l2 LABELS vm)
