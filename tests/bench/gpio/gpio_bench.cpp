// What reading the buttons costs a tick: GpioInputLines::poll() over six lines on the emulated
// chip (real libgpiod, real poll(2) and read(2) on the event fds; umockdev only answers the
// open-time ioctls), idle and with one edge waiting. WriteOneEdge is the test's own write of
// that edge, to subtract. The edge is in the span the tick gets on the first poll after it:
// within one tick by construction.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fake_gpiochip.hpp"
#include "hal/gpio/gpio_input_lines.hpp"

namespace {

using namespace kiosk::hal::gpio;
using kiosk::test::FakeGpioChip;

// glibc hands (argc, argv, envp) to constructors: restart under the preload before main.
__attribute__((constructor)) void run_under_umockdev(int, char** argv, char**) {
  if (FakeGpioChip::available()) return;
  setenv("LD_PRELOAD", "libumockdev-preload.so.0", 1);
  execv("/proc/self/exe", argv);  // only returns on failure; the benchmarks then skip
}

struct Rig {
  std::unique_ptr<FakeGpioChip> chip;
  std::unique_ptr<GpioInputLines> lines;
  std::array<kiosk::hal::LineEvent, 32> out{};
};

std::unique_ptr<Rig> make_rig(benchmark::State& state) {
  if (!FakeGpioChip::available()) {
    state.SkipWithError("umockdev preload not available");
    return nullptr;
  }
  auto rig = std::make_unique<Rig>();
  rig->chip = std::make_unique<FakeGpioChip>("gpiochip7", "bench-gpio",
                                             std::vector<std::string>{"UP", "DOWN", "SELECT", "BACK", "TALK", "PIR"});
  GpioChipConfig c;
  c.chip = "/dev/gpiochip7";
  for (const char* name : {"UP", "DOWN", "SELECT", "BACK", "TALK", "PIR"})
    c.lines.push_back({name, std::nullopt, name, true, Bias::pull_up});
  auto lines = GpioInputLines::open(c, 0);
  if (!lines) {
    state.SkipWithError(lines.error().message.c_str());
    return nullptr;
  }
  rig->lines = std::move(*lines);
  return rig;
}

void GpioPollIdle(benchmark::State& state) {
  auto rig = make_rig(state);
  if (!rig) return;
  for (auto _ : state) benchmark::DoNotOptimize(rig->lines->poll(0, rig->out));
}

void GpioPollOneEdge(benchmark::State& state) {
  auto rig = make_rig(state);
  if (!rig) return;
  std::uint64_t t = 0;
  std::size_t edges = 0;
  for (auto _ : state) {
    ++t;
    rig->chip->inject_edge(2, (t & 1) != 0, t);
    auto n = rig->lines->poll(static_cast<std::int64_t>(t), rig->out);
    edges += n ? *n : 0;
  }
  state.counters["edges_per_poll"] = benchmark::Counter(double(edges) / double(state.iterations()));
}

void WriteOneEdge(benchmark::State& state) {
  auto rig = make_rig(state);
  if (!rig) return;
  std::uint64_t t = 0;
  for (auto _ : state) {
    ++t;
    rig->chip->inject_edge(2, (t & 1) != 0, t);
    state.PauseTiming();
    (void)rig->lines->poll(static_cast<std::int64_t>(t), rig->out);  // drain
    state.ResumeTiming();
  }
}

}  // namespace

BENCHMARK(GpioPollIdle);
BENCHMARK(GpioPollOneEdge);
BENCHMARK(WriteOneEdge);
