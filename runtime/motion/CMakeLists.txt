# kiosk_motion: motion.blob opened in place (validated, zero-copy), frame decoding + FK, features
# and per-state motion graphs. What the box runs; tools/mgc writes the blob.
add_library(kiosk_motion motion_database.cpp motion_validate.cpp)
target_link_libraries(kiosk_motion PUBLIC kiosk_blob kiosk_skeleton kiosk_core Eigen3::Eigen)
