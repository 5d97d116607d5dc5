kiosk_add_fuzz(dataset SOURCE fuzz_dataset.cpp LIBS kiosk_dataset
               SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
