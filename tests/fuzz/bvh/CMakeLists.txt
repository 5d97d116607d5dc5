# libFuzzer target for the BVH reader (and the writer, on whatever the reader accepts).
kiosk_add_fuzz(bvh SOURCE fuzz_bvh.cpp LIBS kiosk_capture SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
