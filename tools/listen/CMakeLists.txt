# listen: what the box would select from a recording (destination id or rejected, text,
# confidence, real-time factor); also prints the grammar generated from a map.
kiosk_add_program(listen SOURCES main.cpp LIBS kiosk_speech_eval nlohmann_json::nlohmann_json)
