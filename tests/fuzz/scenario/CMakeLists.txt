kiosk_add_fuzz(scenario SOURCE fuzz_scenario.cpp LIBS kiosk_hal_sim
               SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
