// The main scenario, run once in --fast mode: a visitor walks up, is greeted, picks the Library
// with chattering buttons, watches the explanation and walks away.
#include <gtest/gtest.h>

#include <vector>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

class LibraryVisit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = scratch_dir("library-by-buttons");
    run_ = new ApplianceRun(run_command(kAppliance + " --board " + kSimBoard + " --content " + kContent +
                                        " --scenario " + kScenarios + "/library-by-buttons.toml --fast --json " +
                                        (dir / "report.json").string()));
    report_ = new nlohmann::json(read_json(dir / "report.json"));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete report_;
  }
  static ApplianceRun* run_;
  static nlohmann::json* report_;
};
ApplianceRun* LibraryVisit::run_ = nullptr;
nlohmann::json* LibraryVisit::report_ = nullptr;

TEST_F(LibraryVisit, RunsToTheEndAndWritesItsReport) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  ASSERT_FALSE(report_->is_discarded());
  EXPECT_GE((*report_)["ticks"].get<int>(), 1000) << "a visit of 34 s is 1,020 ticks";
  EXPECT_EQ((*report_)["overruns"].get<int>(), 0) << "--fast never overruns its simulated clock";
  for (const char* key :
       {"first_frame_ms", "ticks", "overruns", "heap_allocations_in_ticks", "states", "stages", "visits"})
    EXPECT_TRUE(report_->contains(key)) << key;
}

TEST_F(LibraryVisit, GoesThroughTheWholeVisitInOrder) {
  std::vector<std::string> states;
  for (const auto& s : (*report_)["states"]) states.push_back(s["state"].get<std::string>());
  EXPECT_EQ(states, (std::vector<std::string>{"greet", "select", "explain", "farewell", "attract"}));
}

TEST_F(LibraryVisit, ExplainsTheLibraryAndTracesEveryLeg) {
  ASSERT_EQ((*report_)["visits"].size(), 1u);
  const auto& visit = (*report_)["visits"][0];
  EXPECT_EQ(visit["destination"], "library") << "three debounced presses of down from the top of the list";
  EXPECT_TRUE(visit["completed"].get<bool>());
  EXPECT_EQ(visit["legs_explained"], visit["legs_total"]);
  for (const auto& leg : visit["legs"]) {
    EXPECT_GE(leg["trace_ticks"].get<int>(), 15) << leg.dump();
    EXPECT_LE(leg["fingertip_mean_mm"].get<double>(), 15.0) << leg.dump();
    EXPECT_LE(leg["fingertip_max_mm"].get<double>(), 60.0) << leg.dump();
  }
}

TEST_F(LibraryVisit, TracksTheVisitorWithinFiveCentimetres) {
  const auto& truth = (*report_)["tracking"]["truth"];
  ASSERT_GE(truth["samples"].get<int>(), 300);
  EXPECT_LE(truth["error_max_cm"].get<double>(), 5.0);
}

TEST_F(LibraryVisit, AllocatesNothingInTicks) { EXPECT_EQ((*report_)["heap_allocations_in_ticks"].get<int>(), 0); }

TEST_F(LibraryVisit, TimesEveryStage) {
  for (const char* stage : {"input", "tracking", "speech", "state", "planner", "pose", "voice", "render", "present"}) {
    const auto& s = (*report_)["stages"][stage];
    EXPECT_EQ(s["samples"], (*report_)["ticks"]) << stage;
    EXPECT_LE(s["p50_us"].get<double>(), s["p99_us"].get<double>()) << stage;
    EXPECT_LE(s["p99_us"].get<double>(), s["max_us"].get<double>() + 1e-9) << stage;
  }
}

}  // namespace
}  // namespace kiosk::testing
