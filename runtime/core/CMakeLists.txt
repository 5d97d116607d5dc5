# kiosk_core: error values and file access (read, mmap, atomic replace). Used by everything.
add_library(kiosk_core file_io.cpp)
target_include_directories(kiosk_core PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(kiosk_core PUBLIC kiosk_options)
