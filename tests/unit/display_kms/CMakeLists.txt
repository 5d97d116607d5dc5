# The KMS backend's logic without a kernel: output and mode picking with their messages, the
# mounting math, and the presentation state machine over a fake KmsIo.
kiosk_add_test(display_kms_unit_test
  SOURCES output_pick_test.cpp mounting_test.cpp presenter_test.cpp
  LIBS kiosk_display_kms_logic
  LABELS unit)
