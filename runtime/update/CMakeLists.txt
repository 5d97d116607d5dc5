# kiosk_bundle: the content bundle (format, manifest, ed25519 keys, streamed verifying reader,
# writer for the tools) and the semantic check of a content's blobs with the runtime's readers.
# Pure: no OS beyond files. libsodium is found here, GLOBAL, for tools/bundle and firmware/update.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
add_library(kiosk_bundle
  manifest.cpp firmware_version.cpp keys.cpp byte_source.cpp bundle_reader.cpp bundle_writer.cpp content_check.cpp)
target_link_libraries(kiosk_bundle PUBLIC kiosk_core PRIVATE kiosk_planner kiosk_map kiosk_motion PkgConfig::SODIUM kiosk_options)
