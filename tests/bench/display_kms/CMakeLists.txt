# Per-frame cost of the KMS presentation path with the kernel faked (never asserts timings).
kiosk_add_bench(display_kms
  SOURCES kms_present_bench.cpp
  LIBS kiosk_display_kms_logic kiosk_alloc_counter)
target_include_directories(bench_display_kms PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/display_kms)
