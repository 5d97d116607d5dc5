# kiosk_blob: the container format of every blob (DESIGN.md §4): zero-copy validating reader,
# writer for the tools, string tables.
add_library(kiosk_blob reader.cpp writer.cpp strings.cpp format.cpp hash.cpp)
target_link_libraries(kiosk_blob PUBLIC kiosk_core PRIVATE PkgConfig::XXHASH)
