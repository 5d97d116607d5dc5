# Unit tests of the map: routes, legs, lookup, blob validation (runtime/map); map.toml parsing,
# compile checks and the poster (tools/mapc).
kiosk_add_test(map_test
  SOURCES route_finder_test.cpp legs_test.cpp lookup_test.cpp map_view_test.cpp
          toml_source_test.cpp poster_test.cpp
  LIBS kiosk_mapsrc kiosk_map)
