// The synthetic performer keeps to its own body at every seed, not just the default one: for a
// spread of seeds (and 4242, which once bent the right shoulder 63.8° back at 16.6 rad/s), the
// written set re-read by `performer --check` has no joint beyond its range, no joint faster
// than a person's quick reach, and feet that barely slide (the default seed's 1 cm target is
// checked by default_set_test; over many seeds the worst stance slides up to ~1.1 cm).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_tool.hpp"

namespace kiosk {
namespace {

namespace fs = std::filesystem;

// A person's quick reach turns the shoulder and wrist at up to ~10–15 rad/s; a joint that
// flips between frames shows 30–90 rad/s.
constexpr double kPlausiblePeakRadS = 15.0;
constexpr double kFootSlideCm = 1.5;

class SeedSweep : public ::testing::TestWithParam<int> {};

TEST_P(SeedSweep, EveryJointInRangeAndAtHumanSpeed) {
  const int seed = GetParam();
  const auto dir =
      (fs::temp_directory_path() / ("performer-seed-" + std::to_string(seed) + "-" + std::to_string(::getpid())))
          .string();
  fs::remove_all(dir);
  const auto written = test::run_tool(test::performer() + " --out " + dir + " --seed " + std::to_string(seed));
  ASSERT_EQ(written.status, 0) << written.out;
  const auto check = test::run_tool(test::performer() + " --check " + dir + " --json");
  fs::remove_all(dir);
  ASSERT_EQ(check.status, 0) << check.out;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_EQ(j["joint_limit_violations"], 0) << j["joint_limits"].dump(1);
  EXPECT_LE(j["joint_speed_max_overall_rad_s"].get<double>(), kPlausiblePeakRadS) << j["joint_speed_worst_at"];
  EXPECT_LE(j["foot_slide_max_cm"].get<double>(), kFootSlideCm) << j["foot_slide_worst_at"];
}

INSTANTIATE_TEST_SUITE_P(Seeds, SeedSweep, ::testing::Values(2, 3, 4, 6, 7, 12, 15, 26, 30, 38, 4242, 90001));

}  // namespace
}  // namespace kiosk
