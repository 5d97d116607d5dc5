# Map benchmarks: route + legs per destination pair (default campus), OSM compile times.
kiosk_add_bench(map SOURCES bench_map.cpp LIBS kiosk_mapsrc kiosk_map)
