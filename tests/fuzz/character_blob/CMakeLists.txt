# libFuzzer target for the character blob reader (runtime/character). Seeds: a 17-joint character
# compiled by charc as a whole blob (mode byte 0) and rewrapped (mode byte 1).
kiosk_add_fuzz(character_blob SOURCE fuzz_character_blob.cpp LIBS kiosk_character SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
