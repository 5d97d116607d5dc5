# Characters on the default content: a compiled character (the default guide in three flavours
# and proportions, the real CC0 one when present) retargeted along routes, fingertip on the route.
kiosk_add_test(character_route_test
  SOURCES character_route_test.cpp
  LIBS kiosk_charc kiosk_guidechar kiosk_character kiosk_planner kiosk_alloc_counter
  LABELS integration)
if(TARGET character_route_test)
  target_include_directories(character_route_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/character
                             ${PROJECT_SOURCE_DIR}/tests/integration/planner)
  add_dependencies(character_route_test default_motion default_map)
endif()

# The renderer drawing compiled characters on the offscreen display (llvmpipe here).
kiosk_add_test(character_gl_test
  SOURCES character_gl_test.cpp ${PROJECT_SOURCE_DIR}/tests/integration/render/render_harness.cpp
  LIBS kiosk_charc kiosk_guidechar kiosk_render kiosk_render_fixture kiosk_display_offscreen kiosk_image_io
  LABELS integration)
if(TARGET character_gl_test)
  target_include_directories(character_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/character
                             ${PROJECT_SOURCE_DIR}/tests/integration/render)
  set_tests_properties(character_gl_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
endif()
