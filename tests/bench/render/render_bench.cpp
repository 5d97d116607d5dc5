// How long the renderer takes on this machine (targets, issue 7, on llvmpipe with 2 cores):
//   BM_Frame1080p          character + all overlays, render + glFinish      <= 15 ms median
//   BM_Frame1080pReadback  the same plus glReadPixels of the frame (preview, tests)
//   BM_Setup               EGL display + context + FBO + renderer (mesh, programs, font)
//                          <= 150 ms
//   BM_BodyOverBoard960    the appliance's 960x540 frame (board/sim) with the guide in front of
//                          the board, per body_over_board setting: 0 solid (today's passes),
//                          1 solid + route over the body, 2 light + route, 3 outline
// Time is wall time; CPU is the whole process (main thread + llvmpipe's rasterizer threads),
// which stays meaningful on a shared, loaded machine: CPU / 2 is about the wall time an idle
// 2-core machine would take.
// Run: LP_NUM_THREADS=2 build/bin/bench_render --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <vector>

#include "demo_scene.hpp"
#include "hal/display_offscreen/offscreen_display.hpp"
#include "human_figure.hpp"
#include "render/renderer.hpp"

namespace kiosk::render {
namespace {

struct Rig {
  std::unique_ptr<hal::Display> display;
  std::unique_ptr<Renderer> renderer;
};

bool open_rig(Rig& rig, const Skeleton& skeleton, benchmark::State& state, const RendererConfig& config = {},
              int width_px = 1920, int height_px = 1080) {
  auto d = hal::open_offscreen_display({width_px, height_px, hal::EglPlatform::kSurfaceless});
  if (!d) {
    state.SkipWithError(d.error().message.c_str());
    return false;
  }
  rig.display = std::move(*d);
  (void)rig.display->begin_frame();
  auto r = Renderer::create(skeleton, config);
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return false;
  }
  rig.renderer = std::move(*r);
  return true;
}

enum class Content { kAll, kEmpty, kCharacterOnly, kOverlaysOnly };

struct Shot {
  Content content = Content::kAll;
  RendererConfig config;
  int width_px = 1920, height_px = 1080;
  float guide_root_x = 1.45f;
};

void frame_loop(benchmark::State& state, bool readback, const Shot& shot = {}) {
  const Skeleton skeleton = testing::make_test_human();
  Rig rig;
  if (!open_rig(rig, skeleton, state, shot.config, shot.width_px, shot.height_px)) return;
  testing::DemoScene scene;
  testing::make_demo_scene(skeleton, 0.6f, scene, shot.guide_root_x);
  const Content content = shot.content;
  if (content == Content::kEmpty || content == Content::kCharacterOnly) scene.frame.overlays = {};
  if (content == Content::kEmpty || content == Content::kOverlaysOnly) scene.frame.character = nullptr;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(shot.width_px) * shot.height_px * 4);
  const RenderTarget target{rig.display->framebuffer(), shot.width_px, shot.height_px};
  for (int warm = 0; warm < 3; ++warm) {
    (void)rig.display->begin_frame();
    (void)rig.renderer->render(scene.frame, target);
    (void)rig.display->present();
  }
  float reveal = 0;
  for (auto _ : state) {
    reveal = reveal >= 1 ? 0 : reveal + 0.01f;  // the leg grows, like a real explanation
    scene.frame.overlays.current_leg.reveal_fraction = reveal;
    (void)rig.display->begin_frame();
    Status s = rig.renderer->render(scene.frame, target);
    if (!s) {
      state.SkipWithError(s.error().message.c_str());
      break;
    }
    (void)rig.display->present();
    if (readback) (void)rig.display->read_pixels(pixels);
  }
  state.counters["triangles"] = rig.renderer->mesh().triangle_count();
}

void BM_Frame1080p(benchmark::State& state) { frame_loop(state, false); }
void BM_Frame1080pReadback(benchmark::State& state) { frame_loop(state, true); }
// Where the time goes: an empty (cleared) frame, the character alone, the overlays alone.
void BM_Parts1080p(benchmark::State& state) { frame_loop(state, false, Shot{static_cast<Content>(state.range(0))}); }

void BM_BodyOverBoard960(benchmark::State& state) {
  const Skeleton skeleton = testing::make_test_human();
  Shot shot;
  shot.width_px = 960, shot.height_px = 540, shot.guide_root_x = 0.8f;
  shot.config.calibration = default_stage_calibration(shot.config.board, 960, 540);
  BodyOverBoardStyle& b = shot.config.body_over_board;
  const auto setting = state.range(0);
  b.mode = setting == 2   ? BodyOverBoardMode::kLight
           : setting == 3 ? BodyOverBoardMode::kOutline
                          : BodyOverBoardMode::kSolid;
  b.route_over_body = setting == 1 || setting == 2;
  b.pointing_elbow = *skeleton.find("RightForeArm");
  frame_loop(state, false, shot);
}

void BM_Setup(benchmark::State& state) {
  const Skeleton skeleton = testing::make_test_human();
  for (auto _ : state) {
    Rig rig;
    if (!open_rig(rig, skeleton, state)) return;
    benchmark::DoNotOptimize(rig.renderer.get());
  }
}

BENCHMARK(BM_Frame1080p)->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_Frame1080pReadback)->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_Parts1080p)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->ArgName("empty1_char2_ovl3")
    ->DenseRange(1, 3);
BENCHMARK(BM_BodyOverBoard960)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->ArgName("solid0_route1_light2_outline3")
    ->DenseRange(0, 3);
BENCHMARK(BM_Setup)->Unit(benchmark::kMillisecond)->Iterations(8)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace kiosk::render
