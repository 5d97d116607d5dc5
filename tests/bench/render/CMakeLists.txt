# Renderer benchmarks on the offscreen display (llvmpipe here). Never assert timings.
kiosk_add_bench(render
  SOURCES render_bench.cpp
  LIBS kiosk_render kiosk_render_fixture kiosk_display_offscreen)
