# kiosk_mgc: the motion-graph compiler as a library (tests and benchmarks use it); mgc: its
# command line (build/bin/mgc DATASET.toml -o motion.blob [--json report.json] [--threads N]).
add_library(kiosk_mgc motion_set.cpp distance.cpp scc.cpp state_graph.cpp quantise.cpp compile.cpp
            blob_layout.cpp dataset_import.cpp options.cpp)
target_include_directories(kiosk_mgc PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_mgc PUBLIC kiosk_cli kiosk_motion kiosk_dataset kiosk_blob kiosk_skeleton kiosk_core
                      Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads PRIVATE kiosk_options)
kiosk_add_program(mgc SOURCES main.cpp LIBS kiosk_mgc)
