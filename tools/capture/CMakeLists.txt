# kiosk_capture: BVH import/export and Anvil/CSV annotations (offline; used by the tools).
add_library(kiosk_capture bvh_hierarchy.cpp bvh_read.cpp bvh_write.cpp euler.cpp annotation.cpp)
target_include_directories(kiosk_capture PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_capture PUBLIC kiosk_skeleton kiosk_core PRIVATE pugixml::pugixml)
