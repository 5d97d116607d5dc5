kiosk_add_program(blobtool SOURCES main.cpp LIBS kiosk_blob nlohmann_json::nlohmann_json)
