# The route-guide kiosk firmware: one build for the appliance, its HAL, the portable runtime,
# the offline tools and the tests. Presets (CMakePresets.json): dev, release, asan, fuzz.
cmake_minimum_required(VERSION 3.25)
project(route_guide_kiosk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(KIOSK_WERROR "Treat warnings as errors" OFF)
option(KIOSK_FUZZ "Build only the libraries and the libFuzzer targets (clang)" OFF)

# Compiler options every target of the project gets.
add_library(kiosk_options INTERFACE)
target_compile_options(kiosk_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(KIOSK_WERROR)
  target_compile_options(kiosk_options INTERFACE -Werror)
endif()

# Dependencies: Debian packages only (tools/setup/debian-packages.txt).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(pugixml REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# Speech in (pocketsphinx), the guide's voice (espeak-ng), audio I/O (ALSA).
pkg_check_modules(POCKETSPHINX REQUIRED IMPORTED_TARGET pocketsphinx sphinxbase)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
if(NOT KIOSK_FUZZ)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()

include(tools/setup/kiosk_targets.cmake)
enable_testing()

add_subdirectory(runtime)
add_subdirectory(hal)
add_subdirectory(tools)
add_subdirectory(firmware)
add_subdirectory(data)
add_subdirectory(tests)
add_subdirectory(board)  # cmake --install: programs, default content, boards, the systemd unit
