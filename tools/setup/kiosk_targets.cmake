# Helpers every folder uses to declare its programs, tests, fuzz targets and benchmarks.
#
#   kiosk_add_program(NAME SOURCES a.cpp LIBS lib...)   a program in build/bin/ (not in fuzz builds)
#   kiosk_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... [LABELS unit|integration|slow])
#   kiosk_add_fuzz(NAME SOURCE f.cpp LIBS lib... [SEEDS dir])
#   kiosk_add_bench(NAME SOURCES a.cpp LIBS lib...)
#
# Tests are GoogleTest executables registered with CTest under their labels. A fuzz target is a
# libFuzzer entry point (LLVMFuzzerTestOneInput): in the fuzz preset it is linked with libFuzzer
# and registered as a "fuzz-smoke" test running FUZZ_SECONDS (environment) from its seeds; in
# the other presets it is linked with a replay driver that runs every seed file once, as a unit
# test, so a crash found once stays fixed. Benchmarks (Google Benchmark) build as bench_NAME and
# never assert timings.

set(KIOSK_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
# Real captures from outside the project; tests that use them skip when the folder is absent.
set(KIOSK_REALDATA_DIR ${PROJECT_SOURCE_DIR}/../shared/realdata)

function(kiosk_add_program name)
  if(KIOSK_FUZZ)
    return()
  endif()
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ${P_LIBS} kiosk_options)
  # Every program follows the command-line convention; tests/integration/cli runs them all.
  set_property(GLOBAL APPEND PROPERTY KIOSK_PROGRAMS ${name})
endfunction()

function(kiosk_add_test name)
  if(KIOSK_FUZZ)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main kiosk_options)
  target_compile_definitions(${name} PRIVATE
    KIOSK_TEST_DATA_DIR="${KIOSK_TEST_DATA_DIR}"
    KIOSK_REALDATA_DIR="${KIOSK_REALDATA_DIR}"
    KIOSK_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    KIOSK_BUILD_DIR="${CMAKE_BINARY_DIR}"
    KIOSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
endfunction()

function(kiosk_add_fuzz name)
  cmake_parse_arguments(F "" "SOURCE;SEEDS" "LIBS" ${ARGN})
  set(target fuzz_${name})
  # A seed folder that is not in the repository (e.g. ignored files) would pass the replay
  # silently and stop libFuzzer: refuse it here.
  file(GLOB seed_files ${F_SEEDS}/*)
  if(NOT seed_files)
    message(FATAL_ERROR "fuzz target ${name}: no seed files in ${F_SEEDS}")
  endif()
  if(KIOSK_FUZZ)
    add_executable(${target} ${F_SOURCE})
    target_link_libraries(${target} PRIVATE ${F_LIBS} kiosk_options)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    set(corpus ${CMAKE_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${corpus})
    add_test(NAME ${target}
      COMMAND sh -c "exec \"$0\" -max_total_time=\${FUZZ_SECONDS:-10} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \"$1\" \"$2\""
              $<TARGET_FILE:${target}> ${corpus} ${F_SEEDS})
    set_tests_properties(${target} PROPERTIES LABELS fuzz-smoke)
    # fuzz_all builds every fuzz target and only what they need (./dev test and ./dev fuzz).
    if(NOT TARGET fuzz_all)
      add_custom_target(fuzz_all)
    endif()
    add_dependencies(fuzz_all ${target})
  else()
    add_executable(${target} ${F_SOURCE} ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
    target_link_libraries(${target} PRIVATE ${F_LIBS} kiosk_options)
    add_test(NAME ${target}_replay COMMAND ${target} ${F_SEEDS})
    set_tests_properties(${target}_replay PROPERTIES LABELS unit)
  endif()
endfunction()

function(kiosk_add_bench name)
  if(KIOSK_FUZZ)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(bench_${name} ${B_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main kiosk_options)
  target_compile_definitions(bench_${name} PRIVATE
    KIOSK_TEST_DATA_DIR="${KIOSK_TEST_DATA_DIR}"
    KIOSK_REALDATA_DIR="${KIOSK_REALDATA_DIR}"
    KIOSK_BUILD_DIR="${CMAKE_BINARY_DIR}"
    KIOSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
# kiosk_add_all_subdirectories(): adds every direct subfolder that has a CMakeLists.txt, in
# alphabetical order, so a new module or test folder needs no edit of its parent's list.
function(kiosk_add_all_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
