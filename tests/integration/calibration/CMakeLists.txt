# On-site projector calibration end to end: guide-appliance on the sim board, its buttons
# scripted to put the crosshair on where a keystoned projector shows each printed mark; the
# saved file gives the known homography's board corners within 1 px; holding the enter buttons
# at boot, leaving without saving, the recalibration prompt for another board size, and the
# file kept across content updates (kiosk-update installs).
if(TARGET default_motion AND TARGET default_map)
  kiosk_add_test(calibration_appliance_test SOURCES calibration_appliance_test.cpp
    LIBS kiosk_calibration_file kiosk_map kiosk_motion kiosk_update kiosk_blob nlohmann_json::nlohmann_json LABELS integration)
  if(TARGET calibration_appliance_test)
    add_dependencies(calibration_appliance_test guide-appliance kiosk-update default_motion default_map)
    set_tests_properties(calibration_appliance_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
  endif()
endif()
