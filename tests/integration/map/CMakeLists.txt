# The default campus end to end (map.toml -> blob -> routes, the mapc and route programs) and
# real OpenStreetMap imports (West Oakland from python-osmnx-doc; the realdata campus if present).
find_package(nlohmann_json REQUIRED)
kiosk_add_test(map_campus_test SOURCES campus_test.cpp
  LIBS kiosk_mapsrc kiosk_map nlohmann_json::nlohmann_json LABELS integration)
if(NOT KIOSK_FUZZ)
  add_dependencies(map_campus_test mapc route)
endif()
kiosk_add_test(map_osm_test SOURCES osm_test.cpp LIBS kiosk_mapsrc kiosk_map LABELS integration)
