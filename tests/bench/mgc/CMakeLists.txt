kiosk_add_bench(mgc SOURCES mgc_bench.cpp LIBS kiosk_mgc)
