# Unit tests (tests/unit/<module>/), integration tests, fuzz targets and benchmarks; each
# subfolder declares its own with the helpers in kiosk_test.cmake.
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(fuzz)
add_subdirectory(bench)
