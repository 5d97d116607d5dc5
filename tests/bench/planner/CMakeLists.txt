kiosk_add_bench(planner SOURCES planner_bench.cpp LIBS kiosk_planner)
if(TARGET bench_planner)
  add_dependencies(bench_planner default_motion default_map)
endif()
