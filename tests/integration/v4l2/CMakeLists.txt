# hal/v4l2 on a real kernel: vivid streaming Y16 (the VM harness loads the module; elsewhere the
# test finds no vivid node and skips).
kiosk_add_test(v4l2_vivid_test SOURCES vivid_capture_test.cpp LIBS kiosk_hal_v4l2 kiosk_tracking kiosk_test_fake_v4l2 LABELS vm)
# The same test inside the VM, where the kernel's vivid driver gives it a real capture node.
if(TARGET v4l2_vivid_test)
  add_test(NAME vm_v4l2_vivid
    COMMAND ${PROJECT_SOURCE_DIR}/board/vm/vm-test.sh --build-dir ${CMAKE_BINARY_DIR} --suite v4l2_vivid)
  set_tests_properties(vm_v4l2_vivid PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
