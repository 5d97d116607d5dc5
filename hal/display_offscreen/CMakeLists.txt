# kiosk_display_offscreen: hal::Display on EGL surfaceless/device + FBO (tests, CI, preview).
pkg_check_modules(GFX REQUIRED IMPORTED_TARGET egl glesv2)
add_library(kiosk_display_offscreen offscreen_display.cpp)
target_link_libraries(kiosk_display_offscreen PUBLIC kiosk_hal kiosk_core PRIVATE PkgConfig::GFX kiosk_options)
