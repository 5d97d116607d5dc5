# The default content's motion: tools/performer writes the capture set (15 takes, seed 1) into
# build/data/capture/, and tools/mgc compiles it into build/data/motion.blob and its report
# build/data/motion-report.json, as part of ALL. Neither is committed. build/data/capture is the
# performer's alone (it replaces the whole folder, see tools/performer), so data/capture has no
# CMakeLists.txt of its own: its binary folder would hold CMake's files.
if(KIOSK_FUZZ)
  return()
endif()
set(KIOSK_CAPTURE_DIR ${CMAKE_BINARY_DIR}/data/capture CACHE INTERNAL "default capture set")
add_custom_command(
  OUTPUT ${KIOSK_CAPTURE_DIR}/dataset.toml
  COMMAND performer --out ${KIOSK_CAPTURE_DIR} --seed 1 --takes 15
  DEPENDS performer
  COMMENT "performer: writing the default capture set to ${KIOSK_CAPTURE_DIR}"
  VERBATIM)
add_custom_target(default_capture ALL DEPENDS ${KIOSK_CAPTURE_DIR}/dataset.toml)

set(KIOSK_MOTION_BLOB ${CMAKE_BINARY_DIR}/data/motion.blob CACHE INTERNAL "default motion blob")
set(KIOSK_MOTION_REPORT ${CMAKE_BINARY_DIR}/data/motion-report.json CACHE INTERNAL "default motion report")
add_custom_command(
  OUTPUT ${KIOSK_MOTION_BLOB} ${KIOSK_MOTION_REPORT}
  COMMAND mgc ${KIOSK_CAPTURE_DIR}/dataset.toml -o ${KIOSK_MOTION_BLOB} --json ${KIOSK_MOTION_REPORT}
  DEPENDS mgc ${KIOSK_CAPTURE_DIR}/dataset.toml
  COMMENT "mgc: compiling the default capture set into ${KIOSK_MOTION_BLOB}"
  VERBATIM)
add_custom_target(default_motion ALL DEPENDS ${KIOSK_MOTION_BLOB})
add_dependencies(default_motion default_capture)
