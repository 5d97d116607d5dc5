# The command-line convention (runtime/cli/README.md) held by every program the build makes
# (each kiosk_add_program of runtime/, hal/, tools/ and firmware/, which CMake reads before tests/,
# listed in the KIOSK_PROGRAMS property) and by make_test_set.sh:
# --help, --version, an unknown option.
if(KIOSK_FUZZ)
  return()
endif()
get_property(programs GLOBAL PROPERTY KIOSK_PROGRAMS)
list(JOIN programs "," program_list)
kiosk_add_test(cli_programs_test SOURCES cli_programs_test.cpp LIBS kiosk_cli LABELS integration)
target_compile_definitions(cli_programs_test PRIVATE KIOSK_PROGRAMS="${program_list}")
add_dependencies(cli_programs_test ${programs})
