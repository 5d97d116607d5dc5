# Unit tests of the characters: the blob view and humanoid roles (runtime/character), the
# compiler (tools/charc) on generated VRM 1.0 / 0.x / plain files, the real CC0 character
# (skipped without ../shared/realdata) and damaged files.
kiosk_add_test(character_test
  SOURCES character_view_test.cpp charc_test.cpp
  LIBS kiosk_charc kiosk_guidechar kiosk_character)
