# kiosk_update: content updates on the box (DESIGN.md §9): A/B content slots with an atomic
# switch, the installer, boot counting and health bookkeeping, the status, and the sources
# (inbox, USB sticks, HTTP(S) pull with libcurl). Depends on runtime/ only, never on the rest
# of firmware/, so the appliance and kiosk-update share it.
pkg_check_modules(CURL REQUIRED IMPORTED_TARGET libcurl)
add_library(kiosk_update
  durable_fs.cpp slot_state.cpp slot_manifest.cpp installer.cpp content_run.cpp update_status.cpp
  local_sources.cpp http_pull.cpp update_agent.cpp)
target_include_directories(kiosk_update PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_update PUBLIC kiosk_bundle kiosk_core Threads::Threads
  PRIVATE PkgConfig::CURL PkgConfig::SODIUM nlohmann_json::nlohmann_json kiosk_options)
kiosk_add_program(kiosk-update SOURCES kiosk_update_main.cpp LIBS kiosk_update kiosk_cli)
