# preview: a planned route explanation (or a raw BVH clip) rendered as the projected guide over
# the map poster, to PNG frames, a contact sheet and an MP4 (issue 7).
kiosk_add_program(preview
  SOURCES main.cpp options.cpp gl_stage.cpp poster_image.cpp frame_output.cpp panels.cpp
          clip_stage.cpp bvh_preview.cpp
          route_content.cpp route_playback.cpp route_overlay.cpp route_frames.cpp route_preview.cpp route_sheet.cpp
          voice_track.cpp
  LIBS kiosk_render kiosk_image_io kiosk_display_offscreen kiosk_capture kiosk_planner kiosk_map kiosk_motion
       kiosk_voice kiosk_cli kiosk_core)
