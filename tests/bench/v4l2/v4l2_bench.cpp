// Per-frame cost of the V4L2 depth path at 640 x 480 Z16 (target <= 1 ms, no allocation):
//   V4l2Convert/<units>   the buffer -> millimetres conversion alone (1 mm per count: row
//                         copies; 0.1 mm: a table of all counts, made at open)
//   V4l2ReadFrame/<units> read_frame(): poll, DQBUF, convert into the DepthImage, QBUF, plus
//                         the fake driver filling the buffer (FakeDriverFill alone, to subtract)
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "fake_v4l2_io.hpp"
#include "hal/v4l2/depth_convert.hpp"
#include "hal/v4l2/v4l2_depth_source.hpp"

namespace {

using namespace kiosk::hal::v4l2;
constexpr int kW = 640, kH = 480;

float units_of(const benchmark::State& state) { return state.range(0) == 10 ? 1.0f : 0.1f; }

std::vector<std::uint16_t> scene() {
  std::vector<std::uint16_t> counts(kW * kH);
  std::iota(counts.begin(), counts.end(), 500);
  return counts;
}

void V4l2Convert(benchmark::State& state) {
  const auto counts = scene();
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(counts.data()), counts.size() * 2);
  std::vector<std::uint16_t> out(counts.size());
  const DepthConverter converter(DepthLayout{kW, kH, 2 * kW, units_of(state)});
  for (auto _ : state) {
    benchmark::DoNotOptimize(converter.convert(bytes, out));
    benchmark::ClobberMemory();
  }
}

void V4l2ReadFrame(benchmark::State& state) {
  kiosk::test::FakeV4l2Io io;
  V4l2DepthConfig c;
  c.device = "/dev/video2";
  c.intrinsics = {kW, kH, 385.0f, 385.0f, 320.0f, 240.0f};
  c.depth_units_mm = units_of(state);
  auto source = V4l2DepthSource::open(c, io);
  if (!source) {
    state.SkipWithError(source.error().message.c_str());
    return;
  }
  kiosk::tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  const auto counts = scene();
  std::int64_t t = 0;
  for (auto _ : state) {
    io.deliver(counts, t);
    benchmark::DoNotOptimize((*source)->read_frame(t, t + 33'000'000, image));
    t += 33'333'333;
  }
  state.counters["frames"] = static_cast<double>((*source)->stats().frames);
}

void FakeDriverFill(benchmark::State& state) {
  kiosk::test::FakeV4l2Io io;
  V4l2DepthConfig c;
  c.device = "/dev/video2";
  c.intrinsics = {kW, kH, 385.0f, 385.0f, 320.0f, 240.0f};
  auto source = V4l2DepthSource::open(c, io);
  kiosk::tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  const auto counts = scene();
  for (auto _ : state) {
    io.deliver(counts, 0);
    state.PauseTiming();
    (void)(*source)->read_frame(0, 0, image);  // gives the buffer back
    state.ResumeTiming();
  }
}

}  // namespace

// range(0): 10 = 1 mm per count, 1 = 0.1 mm per count.
BENCHMARK(V4l2Convert)->Arg(10)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(V4l2ReadFrame)->Arg(10)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(FakeDriverFill)->Unit(benchmark::kMicrosecond);
