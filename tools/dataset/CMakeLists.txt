# kiosk_dataset: the dataset.toml schema (reader, writer) and take loading through the
# capture importers. Used by tools/performer (writes and checks datasets) and tools/mgc.
add_library(kiosk_dataset dataset.cpp dataset_write.cpp take.cpp same_skeleton.cpp)
target_include_directories(kiosk_dataset PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_dataset PUBLIC kiosk_capture kiosk_core Eigen3::Eigen
                      PRIVATE kiosk_config kiosk_options)
