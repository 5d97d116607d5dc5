# The renderer's CPU-side unit tests (no GL), and the test human shared with the integration
# tests, the benchmarks and tools/preview's demo mode.
add_library(kiosk_render_fixture human_figure.cpp demo_scene.cpp)
target_include_directories(kiosk_render_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kiosk_render_fixture PUBLIC kiosk_render kiosk_skeleton PRIVATE kiosk_options)

kiosk_add_test(render_unit_test
  SOURCES projection_test.cpp mannequin_test.cpp overlays_test.cpp
  LIBS kiosk_render kiosk_render_fixture
  LABELS unit)
