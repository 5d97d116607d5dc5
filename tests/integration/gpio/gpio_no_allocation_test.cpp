// GpioInputLines::poll() allocates nothing per edge or per call: a counting operator new around
// polls that read edges (libgpiod and umockdev allocate with malloc, outside the count; poll()
// itself calls neither at steady state). It found std::stable_sort taking a heap buffer per poll.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>

#include "fake_gpiochip.hpp"
#include "hal/gpio/gpio_input_lines.hpp"
#include "hal/gpio/gpio_output_lines.hpp"

namespace {
std::atomic<long> g_allocations{0};
thread_local bool t_counting = false;  // the test thread only, not umockdev's worker
}  // namespace

// GCC 12 sees the replaced operator delete's free() inlined next to a new-expression.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  if (t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace kiosk::hal::gpio {
namespace {

TEST(GpioNoAllocation, PollAndSetAllocateNothing) {
  if (!test::FakeGpioChip::available()) GTEST_SKIP() << "needs LD_PRELOAD=libumockdev-preload.so.0";
  test::FakeGpioChip chip("gpiochip5", "alloc-gpio", {"A", "B", "LED"});
  GpioChipConfig in;
  in.chip = "/dev/gpiochip5";
  in.lines = {{"a", 0u, "", false, Bias::as_is}, {"b", 1u, "", true, Bias::pull_up}};
  auto lines = GpioInputLines::open(in, 0);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  GpioChipConfig out_config;
  out_config.config_key = "output";
  out_config.chip = "/dev/gpiochip5";
  out_config.lines = {{"led", 2u, "", false, Bias::as_is}};
  auto lamps = GpioOutputLines::open(out_config);
  ASSERT_TRUE(lamps.ok()) << lamps.error().message;
  std::array<LineEvent, 16> out{};
  std::size_t edges = 0;
  const long before = g_allocations.load();
  t_counting = true;
  for (int k = 0; k < 200; ++k) {
    t_counting = false;  // the fake's side (the kernel's, on a board)
    chip.inject_edge(static_cast<std::uint32_t>(k % 2), k % 4 < 2, 1'000 + static_cast<std::uint64_t>(k));
    t_counting = true;
    auto n = (*lines)->poll(2'000, out);
    edges += n ? *n : 0;
    const bool set_ok = (*lamps)->set(0, k % 2 == 0, k).ok();
    t_counting = false;
    ASSERT_TRUE(set_ok);
    t_counting = true;
  }
  t_counting = false;
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(edges, 200u);
}

}  // namespace
}  // namespace kiosk::hal::gpio
