# kiosk_systemd_notify: hal::ServiceNotifier speaking systemd's notify protocol (sd_notify).
add_library(kiosk_systemd_notify systemd_notifier.cpp)
target_link_libraries(kiosk_systemd_notify PUBLIC kiosk_hal kiosk_core PRIVATE kiosk_options)
