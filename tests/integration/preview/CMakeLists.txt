# tools/preview on the default content (build/data/motion.blob, map.blob and poster.png, made by
# the build): a route explanation to frames, a contact sheet and the voice (WAV, MP4 audio), the
# three variants side by side, no voice, and the refusals (unknown destination, a map for
# another board, an unknown voice).
kiosk_add_test(preview_route_test
  SOURCES preview_route_test.cpp
  LIBS kiosk_image_io kiosk_core
  LABELS integration)
if(TARGET preview_route_test)
  add_dependencies(preview_route_test preview mapc default_motion default_map)
  set_tests_properties(preview_route_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
endif()
