// Characters (issue 23), on this machine:
//   BM_Draw960/skinned:0       the demo scene's guide only (no overlays) as today's mannequin,
//                              960x540, render + glFinish
//   BM_Draw960/skinned:1       the same pose retargeted onto a 20k-triangle compiled character
//                              (the default guide at 28 segments), skinned on the GPU, drawn with
//                              its texture, morphs and outline           <= mannequin + 30 %
//   BM_Draw960/skinned:2       the default guide (6.7k triangles) the box draws unless told
//   BM_Retarget                the retargeting + fingertip IK alone (CPU, per tick)
//   BM_Compile10MB             charc on a ~10 MB .glb (62k triangles, a 1536 px grained texture):
//                              load + import + blob layout               <= 2 s
// Run: LP_NUM_THREADS=2 build/bin/bench_character --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "character_fixture.hpp"
#include "demo_scene.hpp"
#include "hal/display_offscreen/offscreen_display.hpp"
#include "human_figure.hpp"
#include "render/renderer.hpp"

namespace kiosk::render {
namespace {

struct Compiled {
  std::vector<std::byte> bytes;
  character::CharacterView view;
};

Compiled compile(const std::string& glb) {
  auto source = kiosk::test::import_file(glb);
  Compiled c{kiosk::test::blob_of(*source), {}};
  c.view = std::move(*character::CharacterView::open(c.bytes, glb));
  return c;
}

std::string character20k() {
  guidechar::GuideOptions o;
  o.segments = 28;
  return kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1, o);
}

void BM_Draw960(benchmark::State& state) {
  const bool skinned = state.range(0) >= 1;
  const Skeleton skeleton = testing::make_test_human();
  auto d = hal::open_offscreen_display({960, 540, hal::EglPlatform::kSurfaceless});
  if (!d) return state.SkipWithError(d.error().message.c_str());
  (void)(*d)->begin_frame();
  auto r = Renderer::create(skeleton, RendererConfig{});
  if (!r) return state.SkipWithError(r.error().message.c_str());
  Compiled c;
  if (skinned) {
    c = compile(state.range(0) == 1 ? character20k() : kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
    if (Status s = (*r)->use_character(c.view, skeleton, *skeleton.find("RightHandIndex3_end")); !s)
      return state.SkipWithError(s.error().message.c_str());
  }
  testing::DemoScene scene;
  testing::make_demo_scene(skeleton, 0.6f, scene);
  scene.frame.overlays = {};
  const RenderTarget target{(*d)->framebuffer(), 960, 540};
  for (int warm = 0; warm < 3; ++warm) {
    (void)(*d)->begin_frame();
    (void)(*r)->render(scene.frame, target);
    (void)(*d)->present();
  }
  for (auto _ : state) {
    (void)(*d)->begin_frame();
    if (Status s = (*r)->render(scene.frame, target); !s) return state.SkipWithError(s.error().message.c_str());
    (void)(*d)->present();
  }
  state.counters["triangles"] = skinned ? (*r)->character_stage()->triangle_count() : (*r)->mesh().triangle_count();
}
BENCHMARK(BM_Draw960)->Arg(0)->Arg(1)->Arg(2)->ArgName("skinned")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Retarget(benchmark::State& state) {
  const Skeleton skeleton = testing::make_test_human();
  const Compiled c = compile(character20k());
  auto r = character::Retargeter::create(c.view, skeleton, *skeleton.find("RightHandIndex3_end"));
  if (!r) return state.SkipWithError(r.error().message.c_str());
  testing::DemoScene scene;
  testing::make_demo_scene(skeleton, 0.6f, scene);
  std::vector<Eigen::Vector3f> pos(static_cast<std::size_t>(r->joint_count()));
  std::vector<Eigen::Quaternionf> rot(pos.size());
  character::RetargetOutput out{pos, rot};
  const character::RetargetInput in{scene.pose_view.joint_positions_world, scene.pose_view.joint_rotations_world};
  for (auto _ : state) {
    r->run(in, out);
    benchmark::DoNotOptimize(out.fingertip_world);
  }
}
BENCHMARK(BM_Retarget)->Unit(benchmark::kMicrosecond);

void BM_Compile10MB(benchmark::State& state) {
  guidechar::GuideOptions o;
  o.segments = 64;
  o.texture_px = 1536;
  o.texture_grain = true;
  const std::string glb = kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1, o);
  for (auto _ : state) {
    std::string warnings;
    auto bytes = read_file_bytes(glb);
    auto model = charc::load_gltf_file(glb, warnings);
    auto source = charc::import_character(*model, glb, {});
    auto writer = charc::compile_character(*source, *bytes, {});
    auto blob = writer->finish();
    benchmark::DoNotOptimize(blob->data());
  }
  state.counters["glb_MB"] = static_cast<double>(std::filesystem::file_size(glb)) / 1e6;
}
BENCHMARK(BM_Compile10MB)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace kiosk::render
