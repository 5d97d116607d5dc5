# kiosk_mapsrc: map sources (map.toml, OpenStreetMap via libosmium), the compiler to map.blob,
# the cairo poster and the JSON report. Offline only: the runtime never links it.
# mapc: the program around it.
find_package(nlohmann_json REQUIRED)
find_package(EXPAT REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-png)

add_library(kiosk_mapsrc toml_source.cpp osm_source.cpp off_network.cpp compile.cpp poster.cpp report_json.cpp
            load_source.cpp)
target_include_directories(kiosk_mapsrc PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_mapsrc
  PUBLIC kiosk_map kiosk_blob kiosk_core
  PRIVATE kiosk_config nlohmann_json::nlohmann_json PkgConfig::CAIRO
          EXPAT::EXPAT BZip2::BZip2 ZLIB::ZLIB Threads::Threads PkgConfig::XXHASH kiosk_options)

kiosk_add_program(mapc SOURCES main.cpp LIBS kiosk_mapsrc kiosk_cli)
