# kiosk_hal_display_kms: hal::KmsDisplay on DRM/KMS (libdrm), GBM, EGL's GBM platform, GLES 3,
# hotplug from libudev. kiosk_display_kms_logic is the part with no device calls (output pick,
# mounting math, the presentation state machine over the KmsIo seam): unit tests and the
# benchmark link only that.
pkg_check_modules(KMS REQUIRED IMPORTED_TARGET egl glesv2 gbm libdrm libudev)

add_library(kiosk_display_kms_logic output_pick.cpp mounting.cpp kms_presenter.cpp kms_options.cpp)
target_link_libraries(kiosk_display_kms_logic PUBLIC kiosk_hal kiosk_core PRIVATE kiosk_options)

add_library(kiosk_hal_display_kms
  drm_probe.cpp drm_kms_io.cpp udev_hotplug.cpp mounting_blit.cpp kms_display.cpp)
target_link_libraries(kiosk_hal_display_kms
  PUBLIC kiosk_hal kiosk_display_kms_logic kiosk_core PkgConfig::KMS PRIVATE kiosk_options)
