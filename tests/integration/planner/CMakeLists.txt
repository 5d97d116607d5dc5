# The planner on the default content (build/data/motion.blob and map.blob, made by the build).
kiosk_add_test(planner_player_test SOURCES guide_player_test.cpp LIBS kiosk_planner LABELS integration)
if(TARGET planner_player_test)
  add_dependencies(planner_player_test default_motion default_map)
endif()
