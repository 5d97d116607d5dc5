# preview: render a capture clip as the projected guide over the map poster (first step of
# issue 7's preview; the planner-driven route explanation comes with issue 6).
kiosk_add_program(preview
  SOURCES main.cpp clip_stage.cpp frame_output.cpp
  LIBS kiosk_render kiosk_image_io kiosk_display_offscreen kiosk_capture)
