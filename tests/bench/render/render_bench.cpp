// How long the renderer takes on this machine (targets, issue 7, on llvmpipe with 2 cores):
//   BM_Frame1080p          character + all overlays, render + glFinish      <= 15 ms median
//   BM_Frame1080pReadback  the same plus glReadPixels of the frame (preview, tests)
//   BM_Setup               EGL display + context + FBO + renderer (mesh, programs, font)
//                          <= 150 ms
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

bool open_rig(Rig& rig, const Skeleton& skeleton, benchmark::State& state) {
  auto d = hal::open_offscreen_display({1920, 1080, hal::EglPlatform::kSurfaceless});
  if (!d) {
    state.SkipWithError(d.error().message.c_str());
    return false;
  }
  rig.display = std::move(*d);
  (void)rig.display->begin_frame();
  auto r = Renderer::create(skeleton, RendererConfig{});
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return false;
  }
  rig.renderer = std::move(*r);
  return true;
}

enum class Content { kAll, kEmpty, kCharacterOnly, kOverlaysOnly };

void frame_loop(benchmark::State& state, bool readback, Content content = Content::kAll) {
  const Skeleton skeleton = testing::make_test_human();
  Rig rig;
  if (!open_rig(rig, skeleton, state)) return;
  testing::DemoScene scene;
  testing::make_demo_scene(skeleton, 0.6f, scene);
  if (content == Content::kEmpty || content == Content::kCharacterOnly) scene.frame.overlays = {};
  if (content == Content::kEmpty || content == Content::kOverlaysOnly) scene.frame.character = nullptr;
  std::vector<std::uint8_t> pixels(1920 * 1080 * 4);
  const RenderTarget target{rig.display->framebuffer(), 1920, 1080};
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
void BM_Parts1080p(benchmark::State& state) { frame_loop(state, false, static_cast<Content>(state.range(0))); }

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
BENCHMARK(BM_Setup)->Unit(benchmark::kMillisecond)->Iterations(8)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace kiosk::render
