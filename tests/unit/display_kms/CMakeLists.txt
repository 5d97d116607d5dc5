# The KMS backend's logic without a kernel: output and mode picking with their messages, the
# mounting math, the board values, and the presentation state machine over a fake KmsIo; and
# the real backend's refusals where there is no card.
kiosk_add_test(display_kms_unit_test
  SOURCES output_pick_test.cpp mounting_test.cpp presenter_test.cpp options_test.cpp
  LIBS kiosk_display_kms_logic
  LABELS unit)
kiosk_add_test(display_kms_open_test
  SOURCES open_errors_test.cpp
  LIBS kiosk_hal_display_kms
  LABELS unit)
