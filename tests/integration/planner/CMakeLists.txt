# The planner on the default content (build/data/motion.blob and map.blob, made by the build):
# eq. (1)'s pose query, the graph search, the guide player, the gaze; one file each.
kiosk_add_test(planner_player_test SOURCES pose_query_test.cpp graph_search_test.cpp guide_player_test.cpp gaze_test.cpp LIBS kiosk_planner kiosk_alloc_counter LABELS integration)
if(TARGET planner_player_test)
  add_dependencies(planner_player_test default_motion default_map)
endif()
