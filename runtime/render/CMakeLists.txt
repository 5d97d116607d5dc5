# kiosk_render: the GLES 3.0 renderer (mannequin, overlays, text, projector warp, test
# pattern, poster). Takes a current context; links GLESv2 only, never EGL.
pkg_check_modules(RENDER_GLES REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(RENDER_TEXT REQUIRED IMPORTED_TARGET freetype2 harfbuzz)
# The body's parts and thicknesses, without GL: the renderer's mannequin and runtime/eval's
# render-free projection of the body read the same numbers.
add_library(kiosk_body_parts body_parts.cpp)
target_link_libraries(kiosk_body_parts PUBLIC kiosk_skeleton)
add_library(kiosk_render
  gl_util.cpp
  projection.cpp
  mannequin_mesh.cpp
  character_renderer.cpp
  skin_palette.cpp
  body_over_board.cpp
  skinned_character_renderer.cpp
  character_stage.cpp
  overlay_batch.cpp
  text.cpp
  overlays.cpp
  test_pattern.cpp
  registration.cpp
  calibration_screen.cpp
  poster.cpp
  renderer.cpp)
target_link_libraries(kiosk_render
  PUBLIC kiosk_body_parts kiosk_character kiosk_skeleton kiosk_core Eigen3::Eigen glm::glm PkgConfig::RENDER_GLES
  PRIVATE PkgConfig::RENDER_TEXT kiosk_options)
kiosk_add_all_subdirectories()
