# kiosk_hal_gpio: the board's buttons, presence sensor (hal::InputLines) and lamps
# (hal::OutputLines) on a GPIO chip through libgpiod 1.6 (README.md).
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET GLOBAL libgpiod>=1.6)

add_library(kiosk_hal_gpio gpio_chip.cpp gpio_input_lines.cpp gpio_output_lines.cpp)
target_link_libraries(kiosk_hal_gpio PUBLIC kiosk_hal PkgConfig::LIBGPIOD PRIVATE kiosk_options)
