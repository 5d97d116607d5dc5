# The default map: data/maps/campus/map.toml compiled by mapc into build/data/map.blob, with the
# wall poster (build/data/poster.png, 100 dpi: 4724 × 3543 px) and the report.
if(NOT KIOSK_FUZZ)
  set(map_out ${CMAKE_BINARY_DIR}/data)
  add_custom_command(
    OUTPUT ${map_out}/map.blob ${map_out}/poster.png ${map_out}/map-report.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${map_out}
    COMMAND mapc ${CMAKE_CURRENT_SOURCE_DIR}/campus/map.toml -o ${map_out}/map.blob
            --poster ${map_out}/poster.png --dpi 100 --json ${map_out}/map-report.json
    DEPENDS mapc ${CMAKE_CURRENT_SOURCE_DIR}/campus/map.toml
    COMMENT "mapc: default campus map -> data/map.blob, data/poster.png"
    VERBATIM)
  add_custom_target(default_map ALL DEPENDS ${map_out}/map.blob ${map_out}/poster.png)
endif()
