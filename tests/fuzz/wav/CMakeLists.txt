kiosk_add_fuzz(wav SOURCE fuzz_wav.cpp LIBS kiosk_core SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
