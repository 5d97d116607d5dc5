# kiosk_map: the map blob at run time: validating zero-copy view, destination lookup, A* route
# search and legs (with their sentences). Portable: no OS calls beyond reading the blob file.
add_library(kiosk_map map_view.cpp route_finder.cpp legs.cpp route_text.cpp destination_lookup.cpp
            registration_names.cpp)
target_link_libraries(kiosk_map PUBLIC kiosk_blob kiosk_core)
