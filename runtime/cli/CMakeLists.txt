# kiosk_cli: the one command-line parser of every program (tools/*, firmware), --version's text
# and the progress line for long work. Runtime-side so that tools/ and firmware/ both use it.
add_library(kiosk_cli cli.cpp output.cpp version.cpp progress.cpp)
target_link_libraries(kiosk_cli PUBLIC kiosk_core)
# The version --version prints comes from project(VERSION) in the top CMakeLists.txt.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS "KIOSK_PROJECT_VERSION=\"${PROJECT_VERSION}\"")
