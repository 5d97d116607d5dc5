kiosk_add_test(capture_test
  SOURCES euler_test.cpp bvh_read_test.cpp bvh_errors_test.cpp bvh_write_test.cpp annotation_test.cpp
  LIBS kiosk_capture LABELS unit)
# Real captures: Debian's assimp-testmodels (CMU) and ../shared/realdata (Bandai-Namco); each
# test skips when its files are absent.
kiosk_add_test(capture_realdata_test SOURCES realdata_test.cpp LIBS kiosk_capture LABELS integration)
