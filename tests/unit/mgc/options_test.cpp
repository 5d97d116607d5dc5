// mgc's options on the shared parser: the values land in CompileOptions, ranges are kept, the old
// spellings still work, the report may go to stdout.
#include "mgc/options.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace kiosk::mgc {
namespace {

std::optional<int> parse(CommandLine& c, const std::vector<std::string>& args) {
  cli::Parser cli("mgc", "test");
  declare_options(cli, c);
  std::FILE* null = std::fopen("/dev/null", "w");
  cli.set_streams(null, null);
  auto exit = cli.parse(args);
  std::fclose(null);
  return exit;
}

TEST(MgcOptions, ValuesLandInTheCompileOptions) {
  CommandLine c;
  ASSERT_EQ(parse(c, {"set.toml", "-o", "m.blob", "--json", "r.json", "--threads", "3", "--window", "9",
                      "--threshold-quantile", "0.2", "--align-2d", "--joint-weight", "Head=0.5",
                      "--joint-weight=Hips=2", "--max-fingertip-error-mm", "4", "--content-version", "12"}),
            std::nullopt);
  EXPECT_EQ(c.dataset, "set.toml");
  EXPECT_EQ(c.output, "m.blob");
  EXPECT_EQ(c.report, "r.json");
  EXPECT_EQ(c.compile.distance.threads, 3);
  EXPECT_EQ(c.compile.distance.window_frames, 9);
  EXPECT_DOUBLE_EQ(c.compile.threshold.quantile, 0.2);
  EXPECT_TRUE(c.compile.distance.align_2d);
  EXPECT_DOUBLE_EQ(c.compile.joint_weights.at("Head"), 0.5);
  EXPECT_DOUBLE_EQ(c.compile.joint_weights.at("Hips"), 2.0);
  EXPECT_DOUBLE_EQ(c.compile.quantise.max_fingertip_error_m, 0.004);
  EXPECT_EQ(c.compile.content_version, 12u);
}

TEST(MgcOptions, OldSpellingsAndReportOnStdout) {
  CommandLine c;
  ASSERT_EQ(parse(c, {"set.toml", "--output", "m.blob", "--report", "r.json"}), std::nullopt);
  EXPECT_EQ(c.output, "m.blob");
  EXPECT_EQ(c.report, "r.json");
  CommandLine d;
  ASSERT_EQ(parse(d, {"set.toml", "-o", "m.blob", "--json"}), std::nullopt);
  EXPECT_EQ(d.report, "");
}

TEST(MgcOptions, RefusedValuesAreUsageErrors) {
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"set.toml"},                                             // no -o
                                             {"-o", "m.blob"},                                         // no dataset
                                             {"set.toml", "-o", "m.blob", "--content-version", "-1"},  // was 2^64-1
                                             {"set.toml", "-o", "m.blob", "--threads", "-2"},
                                             {"set.toml", "-o", "m.blob", "--threshold-m", "-0.5"},
                                             {"set.toml", "-o", "m.blob", "--max-fingertip-error-mm", "0"},
                                             {"set.toml", "-o", "m.blob", "--joint-weight", "Head"},
                                             {"set.toml", "-o", "m.blob", "--window", "1e3"},
                                             {"set.toml", "-o", "m.blob", "--frobnicate"}}) {
    CommandLine c;
    EXPECT_EQ(parse(c, bad), 2) << bad.back();
  }
}

}  // namespace
}  // namespace kiosk::mgc
