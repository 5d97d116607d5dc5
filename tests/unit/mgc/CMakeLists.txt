kiosk_add_test(mgc_unit_test SOURCES transitions_test.cpp scc_test.cpp quantise_test.cpp options_test.cpp LIBS kiosk_mgc LABELS unit)
