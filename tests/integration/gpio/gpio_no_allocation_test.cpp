// GpioInputLines::poll() allocates nothing per edge or per call: the project's counting operator
// new (firmware/loop/alloc_counter), on the test thread only, around polls that read edges
// (libgpiod and umockdev allocate with malloc, outside the count; poll() itself calls neither at
// steady state). It found std::stable_sort taking a heap buffer per poll.
#include <gtest/gtest.h>

#include <array>

#include "fake_gpiochip.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "hal/gpio/gpio_input_lines.hpp"
#include "hal/gpio/gpio_output_lines.hpp"

namespace kiosk::hal::gpio {
namespace {

using firmware::alloc_counter::set_counting;  // the test thread only, not umockdev's worker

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
  const auto before = firmware::alloc_counter::count();
  set_counting(true);
  for (int k = 0; k < 200; ++k) {
    set_counting(false);  // the fake's side (the kernel's, on a board)
    chip.inject_edge(static_cast<std::uint32_t>(k % 2), k % 4 < 2, 1'000 + static_cast<std::uint64_t>(k));
    set_counting(true);
    auto n = (*lines)->poll(2'000, out);
    edges += n ? *n : 0;
    const bool set_ok = (*lamps)->set(0, k % 2 == 0, k).ok();
    set_counting(false);
    ASSERT_TRUE(set_ok);
    set_counting(true);
  }
  set_counting(false);
  EXPECT_EQ(firmware::alloc_counter::count() - before, 0u);
  EXPECT_EQ(edges, 200u);
}

}  // namespace
}  // namespace kiosk::hal::gpio
