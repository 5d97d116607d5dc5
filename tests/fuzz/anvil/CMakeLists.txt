# libFuzzer target for the Anvil XML and CSV annotation readers.
kiosk_add_fuzz(anvil SOURCE fuzz_anvil.cpp LIBS kiosk_capture SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
