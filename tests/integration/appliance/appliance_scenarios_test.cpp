// The shipped scenarios besides the main visit (tests/scenarios/*.toml, which a person runs the
// same way: guide-appliance --board board/sim/board.toml --content build/data --scenario FILE),
// each in --fast mode: the states the guide goes through, what it explained and whether to the
// end, the tracker on the visitor, no heap allocation in ticks.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

struct Visit {
  std::string destination;
  bool completed = false;
};

struct Expected {
  std::string scenario;
  std::vector<std::string> states;
  std::vector<Visit> visits;
};

void PrintTo(const Expected& e, std::ostream* os) { *os << e.scenario; }

class Scenario : public ::testing::TestWithParam<Expected> {};

TEST_P(Scenario, RunsAsAVisitorWouldLiveIt) {
  const Expected& e = GetParam();
  const auto dir = scratch_dir(e.scenario);
  const auto run = run_command(kAppliance + " --board " + kSimBoard + " --content " + kContent + " --scenario " +
                               kScenarios + "/" + e.scenario + ".toml --fast --json " + (dir / "report.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = read_json(dir / "report.json");
  ASSERT_FALSE(report.is_discarded());
  std::vector<std::string> states;
  for (const auto& s : report["states"]) states.push_back(s["state"].get<std::string>());
  EXPECT_EQ(states, e.states);
  ASSERT_EQ(report["visits"].size(), e.visits.size()) << report["visits"].dump(1);
  for (std::size_t i = 0; i < e.visits.size(); ++i) {
    const auto& v = report["visits"][i];
    EXPECT_EQ(v["destination"], e.visits[i].destination) << i;
    EXPECT_EQ(v["completed"].get<bool>(), e.visits[i].completed) << i;
    if (e.visits[i].completed) {
      EXPECT_EQ(v["legs_explained"], v["legs_total"]) << i;
    }
  }
  EXPECT_LE(report["tracking"]["truth"]["error_max_cm"].get<double>(), 5.0);
  EXPECT_EQ(report["heap_allocations_in_ticks"].get<int>(), 0);
  EXPECT_EQ(report["overruns"].get<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, Scenario,
    ::testing::Values(Expected{"visitor-leaves-mid-explanation",
                               {"greet", "select", "explain", "farewell", "attract"},
                               {{"library", false}}},
                      Expected{"new-choice-mid-explanation",
                               {"greet", "select", "explain", "select", "explain", "farewell", "attract"},
                               {{"library", false}, {"administration", true}}},
                      Expected{"nobody-chooses", {"greet", "select", "farewell", "attract"}, {}},
                      Expected{
                          "two-visitors", {"greet", "select", "explain", "farewell", "attract"}, {{"library", true}}}),
    [](const auto& info) {
      std::string name = info.param.scenario;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

}  // namespace
}  // namespace kiosk::testing
