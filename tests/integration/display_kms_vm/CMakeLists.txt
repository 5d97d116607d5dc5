# The KMS backend on a real kernel DRM driver: kms_vm_check runs inside qemu (bochs), started
# by board/vm/vm-test.sh, which builds the initramfs and collects the VMTEST lines from the
# serial console. Label "vm": skipped (exit 77) where qemu or the kernel image is missing.
kiosk_add_program(kms_vm_check
  SOURCES kms_vm_check.cpp scanout_reader.cpp malloc_counter.cpp
  LIBS kiosk_hal_display_kms kiosk_display_offscreen kiosk_render kiosk_render_fixture)

add_test(NAME vm_display_kms
  COMMAND ${PROJECT_SOURCE_DIR}/board/vm/vm-test.sh --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(vm_display_kms PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 900)

# The appliance itself in the VM (board/vm/suites/appliance_kms.sh): guide-appliance with the
# VM board ([display] backend = "kms") through the VM's short visit, atomic with a hotplug and
# legacy forced; its reports come back over the console and appliance_kms_check.py checks
# them on the host. Needs guide-appliance and the default content (build/data).
add_test(NAME vm_appliance_kms
  COMMAND ${PROJECT_SOURCE_DIR}/board/vm/vm-test.sh --build-dir ${CMAKE_BINARY_DIR} --suite appliance_kms)
set_tests_properties(vm_appliance_kms PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 900)
