# libFuzzer target for the map blob reader (and routes/legs on whatever it accepts). Seeds: the
# default campus as a whole blob (mode byte 0) and as wrapped sections (mode byte 1).
kiosk_add_fuzz(map_blob SOURCE fuzz_map_blob.cpp LIBS kiosk_map SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
