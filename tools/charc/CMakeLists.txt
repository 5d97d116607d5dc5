# kiosk_charc: the character compiler's library (glTF / VRM import through Debian's TinyGLTF,
# the humanoid map, the blob layout); charc: the program around it. Offline only.
find_package(TinyGLTF REQUIRED)
add_library(kiosk_charc gltf_access.cpp humanoid_map.cpp skeleton_import.cpp mesh_import.cpp gltf_import.cpp
            compile.cpp report_json.cpp)
target_include_directories(kiosk_charc PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_charc
  PUBLIC kiosk_character kiosk_blob kiosk_core TinyGLTF::TinyGLTF
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus kiosk_options)
kiosk_add_program(charc SOURCES main.cpp LIBS kiosk_charc kiosk_cli)
