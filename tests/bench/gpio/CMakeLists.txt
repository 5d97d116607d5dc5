# GPIO input lines per tick: GpioInputLines::poll on the emulated chip of tests/integration/gpio
# (the bench restarts itself under umockdev's preload).
kiosk_add_bench(gpio SOURCES gpio_bench.cpp LIBS kiosk_hal_gpio kiosk_test_fake_gpiochip)
