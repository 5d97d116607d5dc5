# kiosk_input: the board's input lines above the HAL: the raw edge type and the debouncer.
add_library(kiosk_input debouncer.cpp)
target_link_libraries(kiosk_input PUBLIC kiosk_core PRIVATE kiosk_options)
