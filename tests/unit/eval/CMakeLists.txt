kiosk_add_test(eval_test SOURCES body_projection_test.cpp facing_test.cpp LIBS kiosk_eval)
target_include_directories(eval_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/planner)
