# kiosk_core: error values, file access (read, mmap, atomic replace), strict numbers from text and WAV files. Used by everything.
add_library(kiosk_core file_io.cpp number_text.cpp resident_window.cpp run_program.cpp wav.cpp)
target_include_directories(kiosk_core PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(kiosk_core PUBLIC kiosk_options)
