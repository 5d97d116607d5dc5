// evaluate over several capture sets: a report per set and each measure's worst, and the seed
// list's parsing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "capture_sets.hpp"
#include "core/run_program.hpp"

namespace {

using kiosk::evaluate::parse_seed_list;

const std::string kBin = KIOSK_BIN_DIR;
const std::string kData = std::string(KIOSK_BUILD_DIR) + "/data";

nlohmann::json run_evaluate(const std::vector<std::string>& extra, const std::string& name) {
  const std::string json = (std::filesystem::temp_directory_path() / (name + ".json")).string();
  std::vector<std::string> argv = {
      kBin + "/evaluate", "--map", kData + "/map.blob", "--routes", "2", "--visitors", "1", "--variant", "full",
      "--json",           json};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const std::string log = json + ".log";
  kiosk::Status s = kiosk::run_program(argv, log);
  EXPECT_TRUE(s) << s.error().message;
  std::ifstream in(json);
  nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  std::filesystem::remove(json);
  std::filesystem::remove(log);
  return report;
}

TEST(SeedList, ListsAndRanges) {
  EXPECT_EQ(parse_seed_list("7").value(), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parse_seed_list("1,7-9,12").value(), (std::vector<std::uint64_t>{1, 7, 8, 9, 12}));
  for (const char* bad : {"", "7,", "a", "9-7", "1-5000", "-3", "7 8"}) {
    auto r = parse_seed_list(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find("--content-seeds"), std::string::npos) << r.error().message;
  }
}

TEST(WorstOf, LargerOrSmallerIsWorse) {
  nlohmann::json a = {
      {"variants",
       {{"full", {{"fingertip_error_mm", {{"p95", 8.0}}}, {"view", {{"facing_visitor_share", {{"all", 0.9}}}}}}}}}};
  nlohmann::json b = {
      {"variants",
       {{"full", {{"fingertip_error_mm", {{"p95", 11.0}}}, {"view", {{"facing_visitor_share", {{"all", 0.7}}}}}}}}}};
  nlohmann::json w = kiosk::evaluate::worst_of({"a", "b"}, {a, b});
  EXPECT_EQ(w["full"]["fingertip_p95_mm"]["value"].get<double>(), 11.0);
  EXPECT_EQ(w["full"]["fingertip_p95_mm"]["set"], "b");
  EXPECT_EQ(w["full"]["facing_visitor_share"]["value"].get<double>(), 0.7);
  EXPECT_FALSE(w["full"].contains("transition_speed_ratio"));  // in neither report
}

// The same blob twice gives the same numbers twice, and the worst is theirs; a performer seed
// is built, evaluated and named.
TEST(EvaluateSets, EachSetAndTheWorst) {
  nlohmann::json r = run_evaluate({"--motion", kData + "/motion.blob", "--motion", kData + "/motion.blob",
                                   "--content-seeds", "5", "--content-takes", "3"},
                                  "evaluate_sets_test");
  ASSERT_TRUE(r.is_object());
  ASSERT_EQ(r["capture_sets"].size(), 3u);
  const auto& one = r["capture_sets"][0]["variants"]["full"];
  const auto& two = r["capture_sets"][1]["variants"]["full"];
  EXPECT_EQ(one["fingertip_error_mm"], two["fingertip_error_mm"]);
  EXPECT_EQ(r["capture_sets"][2]["capture_set"], "performer seed 5");
  EXPECT_GT(r["capture_sets"][2]["variants"]["full"]["pointing_ticks"].get<int>(), 0);
  const auto& worst = r["worst"]["full"];
  double p95 = 0;
  for (const auto& set : r["capture_sets"])
    p95 = std::max(p95, set["variants"]["full"]["fingertip_error_mm"]["p95"].get<double>());
  EXPECT_EQ(worst["fingertip_p95_mm"]["value"].get<double>(), p95);
  EXPECT_FALSE(one["worst_fingertip_ticks"].empty());
}

TEST(EvaluateSets, OneSetKeepsTheSingleReport) {
  nlohmann::json r = run_evaluate({"--motion", kData + "/motion.blob"}, "evaluate_one_set_test");
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r.contains("variants"));
  EXPECT_FALSE(r.contains("capture_sets"));
}

}  // namespace
