kiosk_add_program(bundle SOURCES main.cpp LIBS kiosk_cli kiosk_bundle nlohmann_json::nlohmann_json)
