# kiosk_character: the character blob at run time (a skinned glTF / VRM character compiled by
# tools/charc): validating zero-copy view, the humanoid bone set, retargeting the capture's pose
# onto the character's own skeleton (with the planner's arm IK for the fingertip), blinking.
# Portable: no GL, no files beyond the blob's bytes.
add_library(kiosk_character character_view.cpp humanoid.cpp retarget.cpp)
target_link_libraries(kiosk_character PUBLIC kiosk_blob kiosk_skeleton kiosk_planner kiosk_core Eigen3::Eigen)
