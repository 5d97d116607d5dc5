# The default character: guidechar writes the project's own stylised guide (build/data/guide.glb,
# VRM 1.0, made from code) and charc compiles it into build/data/character.blob with its report.
if(NOT KIOSK_FUZZ)
  set(char_out ${CMAKE_BINARY_DIR}/data)
  add_custom_command(
    OUTPUT ${char_out}/guide.glb ${char_out}/character.blob ${char_out}/character-report.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${char_out}
    COMMAND guidechar -o ${char_out}/guide.glb
    COMMAND charc ${char_out}/guide.glb -o ${char_out}/character.blob --report ${char_out}/character-report.json
    DEPENDS guidechar charc
    COMMENT "guidechar + charc: the default guide character -> data/character.blob"
    VERBATIM)
  add_custom_target(default_character ALL DEPENDS ${char_out}/character.blob)
endif()
