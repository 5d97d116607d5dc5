# kiosk_image_io: PNG read/write (libpng) and image comparison, for tests and tools only.
pkg_check_modules(IMAGE_PNG REQUIRED IMPORTED_TARGET libpng)
add_library(kiosk_image_io png_image.cpp)
target_link_libraries(kiosk_image_io PUBLIC kiosk_core PRIVATE PkgConfig::IMAGE_PNG kiosk_options)
