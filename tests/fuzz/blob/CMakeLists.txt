kiosk_add_fuzz(blob SOURCE fuzz_blob.cpp LIBS kiosk_blob SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
