# kiosk_config: checked reading of TOML configs (board.toml, scenarios) with file:line: key errors.
add_library(kiosk_config toml_reader.cpp)
target_link_libraries(kiosk_config PUBLIC kiosk_core tomlplusplus::tomlplusplus PRIVATE kiosk_options)
