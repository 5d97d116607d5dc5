# Verify + install of a 64 MB bundle (warm and cold page cache) and the installer's memory peak.
if(TARGET default_motion AND TARGET default_map)
  kiosk_add_bench(update SOURCES install_bench.cpp LIBS kiosk_update kiosk_blob)
  add_dependencies(bench_update kiosk-update default_motion default_map)
  target_compile_definitions(bench_update PRIVATE KIOSK_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endif()
