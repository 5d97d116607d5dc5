# GL tests of the renderer on the offscreen display (llvmpipe here): golden images, fingertip
# landing after the warp, Japanese glyphs, a 1080p frame, calibration refusal, the display, the
# mouth opening, the body over the board (lighter, outline, the route over it).
kiosk_add_test(render_gl_test
  SOURCES render_harness.cpp golden_test.cpp behaviour_test.cpp display_test.cpp mouth_test.cpp
          body_over_board_test.cpp
  LIBS kiosk_render kiosk_render_fixture kiosk_display_offscreen kiosk_image_io
  LABELS integration)
set_tests_properties(render_gl_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")

# tools/preview end to end (needs the preview program built).
kiosk_add_test(render_preview_test
  SOURCES preview_test.cpp
  LIBS kiosk_image_io
  LABELS integration)
add_dependencies(render_preview_test preview)
set_tests_properties(render_preview_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
