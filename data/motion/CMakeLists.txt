# The default motion.blob: tools/mgc compiles the performer's capture set (data/capture) into
# build/data/motion.blob and its report build/data/motion-report.json, as part of ALL.
if(KIOSK_FUZZ OR NOT TARGET default_capture)
  return()
endif()
set(KIOSK_MOTION_BLOB ${CMAKE_BINARY_DIR}/data/motion.blob CACHE INTERNAL "default motion blob")
set(KIOSK_MOTION_REPORT ${CMAKE_BINARY_DIR}/data/motion-report.json CACHE INTERNAL "default motion report")
add_custom_command(
  OUTPUT ${KIOSK_MOTION_BLOB} ${KIOSK_MOTION_REPORT}
  COMMAND mgc ${KIOSK_CAPTURE_DIR}/dataset.toml -o ${KIOSK_MOTION_BLOB} --report ${KIOSK_MOTION_REPORT}
  DEPENDS mgc ${KIOSK_CAPTURE_DIR}/dataset.toml
  COMMENT "mgc: compiling the default capture set into ${KIOSK_MOTION_BLOB}"
  VERBATIM)
add_custom_target(default_motion ALL DEPENDS ${KIOSK_MOTION_BLOB})
add_dependencies(default_motion default_capture)
