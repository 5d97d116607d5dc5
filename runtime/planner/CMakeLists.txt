# kiosk_planner: eq. (1) pose queries, graph search, playback, fingertip IK and gaze (issue 6).
add_library(kiosk_planner arm_chain.cpp chest_facing.cpp arm_ik.cpp inertializer.cpp pose_query.cpp graph_search.cpp graph_search_both_ways.cpp landmark_bounds.cpp leg_planner.cpp nearest_pose.cpp correction.cpp gaze.cpp guide_player.cpp route_segments.cpp
  route_explanation.cpp)
target_link_libraries(kiosk_planner PUBLIC kiosk_motion kiosk_map)
target_link_libraries(kiosk_planner PUBLIC kiosk_skeleton kiosk_core)
