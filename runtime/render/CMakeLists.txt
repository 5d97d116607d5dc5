# kiosk_render: the GLES 3.0 renderer (mannequin, overlays, text, projector warp, test
# pattern, poster). Takes a current context; links GLESv2 only, never EGL.
pkg_check_modules(RENDER_GLES REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(RENDER_TEXT REQUIRED IMPORTED_TARGET freetype2 harfbuzz)
add_library(kiosk_render
  gl_util.cpp
  projection.cpp
  body_parts.cpp
  mannequin_mesh.cpp
  character_renderer.cpp
  overlay_batch.cpp
  text.cpp
  overlays.cpp
  test_pattern.cpp
  poster.cpp
  renderer.cpp)
target_link_libraries(kiosk_render
  PUBLIC kiosk_skeleton kiosk_core Eigen3::Eigen glm::glm PkgConfig::RENDER_GLES
  PRIVATE PkgConfig::RENDER_TEXT kiosk_options)
kiosk_add_all_subdirectories()
