# Unit tests of runtime/tracking, on depth frames from the sim depth camera (hal/sim): the
# tracked position against the scenario's truth, presence, several people, allocation.
kiosk_add_test(tracking_test
  SOURCES tracker_accuracy_test.cpp tracker_presence_test.cpp tracker_allocation_test.cpp
  LIBS kiosk_tracking kiosk_hal_sim kiosk_alloc_counter)
