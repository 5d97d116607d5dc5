# runtime/cli: the shared command-line parser (flags, values, repeats, positionals, subcommands,
# strict numbers, generated usage, exit codes) and the progress line.
kiosk_add_test(cli_test SOURCES cli_test.cpp progress_test.cpp LIBS kiosk_cli)
