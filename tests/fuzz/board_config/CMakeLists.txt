kiosk_add_fuzz(board_config SOURCE fuzz_board_config.cpp LIBS kiosk_board_config
               SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
