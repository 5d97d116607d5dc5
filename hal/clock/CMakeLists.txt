# kiosk_clock: hal::Clock backends: CLOCK_MONOTONIC with absolute sleeps, and the simulated
# clock of --fast runs and tests.
add_library(kiosk_clock monotonic_clock.cpp)
target_link_libraries(kiosk_clock PUBLIC kiosk_hal kiosk_core PRIVATE kiosk_options)
