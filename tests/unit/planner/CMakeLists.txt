kiosk_add_test(planner_test SOURCES arm_ik_test.cpp inertializer_test.cpp LIBS kiosk_planner)
