# kiosk_hal: the HAL's interfaces (hal/include/hal/*.hpp) and the one include root of its
# backends: every backend library links it and is included as "hal/<backend>/<file>.hpp".
# The interfaces speak in plain runtime types (core/result, tracking/depth_image,
# input/line_event): hal depends on runtime, never the other way.
add_library(kiosk_hal INTERFACE)
target_include_directories(kiosk_hal INTERFACE ${PROJECT_SOURCE_DIR}/hal/include ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_hal INTERFACE kiosk_core kiosk_tracking kiosk_input)
kiosk_add_all_subdirectories()
