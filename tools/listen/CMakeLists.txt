# listen: what the box would select from a recording (destination id or rejected, text,
# confidence, real-time factor), or live from an ALSA microphone (--device); also prints the
# grammar generated from a map.
kiosk_add_program(listen SOURCES main.cpp live.cpp LIBS kiosk_cli kiosk_speech_eval kiosk_audio_alsa kiosk_clock nlohmann_json::nlohmann_json)
