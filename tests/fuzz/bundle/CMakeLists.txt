kiosk_add_fuzz(bundle SOURCE fuzz_bundle.cpp LIBS kiosk_bundle SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
