# libFuzzer target for charc's glb import (TinyGLTF + tools/charc). Seed: a 17-joint plain glTF
# character (one triangle per bone, a "blink" morph), 5.7 kB.
kiosk_add_fuzz(character_glb SOURCE fuzz_character_glb.cpp LIBS kiosk_charc SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
