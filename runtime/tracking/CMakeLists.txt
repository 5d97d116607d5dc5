# kiosk_tracking: depth image -> the visitor on the floor (background model, blobs, floor
# position, smoothing, presence). Portable: no OS calls, no allocation per frame.
add_library(kiosk_tracking tracker.cpp tracker_settings.cpp background_model.cpp blob_finder.cpp sensor_pose.cpp)
target_link_libraries(kiosk_tracking PUBLIC kiosk_core Eigen3::Eigen)
