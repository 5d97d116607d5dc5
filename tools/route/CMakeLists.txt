# route: prints the route and its legs between two destinations of a map blob (text or JSON).
find_package(nlohmann_json REQUIRED)
kiosk_add_program(route SOURCES main.cpp LIBS kiosk_cli kiosk_planner kiosk_map nlohmann_json::nlohmann_json)
