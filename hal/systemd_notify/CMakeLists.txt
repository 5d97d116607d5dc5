# kiosk_systemd_notify: hal::ServiceNotifier speaking systemd's notify protocol (sd_notify).
add_library(kiosk_systemd_notify systemd_notifier.cpp)
target_include_directories(kiosk_systemd_notify PUBLIC ${PROJECT_SOURCE_DIR}/hal/include ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(kiosk_systemd_notify PUBLIC kiosk_core PRIVATE kiosk_options)
