# Unit tests (tests/unit/<module>/), integration tests, fuzz targets and benchmarks; each
# subfolder declares its own with the helpers in tools/setup/kiosk_targets.cmake. The fuzz
# preset builds only the fuzz targets.
add_subdirectory(fuzz)
if(KIOSK_FUZZ)
  return()
endif()
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(bench)
