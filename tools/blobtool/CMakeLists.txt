kiosk_add_program(blobtool SOURCES main.cpp LIBS kiosk_cli kiosk_blob kiosk_motion kiosk_map nlohmann_json::nlohmann_json)
