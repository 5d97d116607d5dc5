# evaluate: the paper's three variants compared in numbers on a motion blob and a map.
kiosk_add_program(evaluate SOURCES main.cpp capture_sets.cpp metrics.cpp scenarios.cpp view_metrics.cpp character_metrics.cpp
  LIBS kiosk_cli kiosk_eval kiosk_character kiosk_planner kiosk_map kiosk_motion nlohmann_json::nlohmann_json)
