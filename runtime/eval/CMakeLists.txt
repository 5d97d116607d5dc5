# kiosk_eval: render-free measures of how the guide looks to the visitor (issue 22), shared by
# tools/evaluate, the appliance's report and performer --check.
add_library(kiosk_eval body_projection.cpp facing.cpp guide_view.cpp player_view.cpp)
target_link_libraries(kiosk_eval PUBLIC kiosk_planner kiosk_motion kiosk_skeleton kiosk_core Eigen3::Eigen
  PRIVATE kiosk_body_parts)
