# Characters (issue 23): skinning + draw of a 20k-triangle character vs the mannequin at 960x540
# on the offscreen display (llvmpipe here), the retargeting per tick, charc on a ~10 MB glb.
# Never assert timings.
kiosk_add_bench(character
  SOURCES character_bench.cpp
  LIBS kiosk_charc kiosk_guidechar kiosk_render kiosk_render_fixture kiosk_display_offscreen)
if(TARGET bench_character)
  target_include_directories(bench_character PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/character)
  target_link_libraries(bench_character PRIVATE GTest::gtest)  # the shared test fixture checks with EXPECT
endif()
