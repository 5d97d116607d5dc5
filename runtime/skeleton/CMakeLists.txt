# kiosk_skeleton: joint hierarchy, poses, forward kinematics, clips and resampling.
add_library(kiosk_skeleton skeleton.cpp clip.cpp)
target_link_libraries(kiosk_skeleton PUBLIC kiosk_core Eigen3::Eigen)
