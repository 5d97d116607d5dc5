# kiosk_hal_v4l2: hal::DepthSource on a V4L2 16-bit depth camera (Z16 through uvcvideo), mmap
# streaming behind a thin syscall seam (README.md). Kernel headers only.
add_library(kiosk_hal_v4l2_convert depth_convert.cpp)
target_link_libraries(kiosk_hal_v4l2_convert PUBLIC kiosk_hal PRIVATE kiosk_options)

add_library(kiosk_hal_v4l2 v4l2_io.cpp v4l2_config.cpp v4l2_depth_source.cpp)
target_link_libraries(kiosk_hal_v4l2 PUBLIC kiosk_hal kiosk_hal_v4l2_convert PRIVATE kiosk_options)
