kiosk_add_fuzz(calibration_file SOURCE fuzz_calibration_file.cpp LIBS kiosk_calibration_file
               SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
