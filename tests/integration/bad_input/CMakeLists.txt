# The bad-input corpus (issue 21): every program against damaged blobs (re-sealed), folders,
# /dev/zero, FIFOs, truncated files, bad numbers and unwritable outputs, made at test time from
# the default content. About 50 runs of the tools, well under a minute.
kiosk_add_test(bad_input_test SOURCES bad_input_test.cpp damage.cpp LIBS kiosk_blob kiosk_core LABELS integration)
if(TARGET bad_input_test)
  add_dependencies(bad_input_test guide-appliance blobtool bvhinfo evaluate listen mapc mgc performer preview
                   default_motion default_map)
  set_tests_properties(bad_input_test PROPERTIES TIMEOUT 180)
endif()
