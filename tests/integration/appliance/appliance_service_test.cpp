// The appliance as a service, through the program: --check-config on the sim board and the
// default content (0), on a board with a bad key, a missing board and damaged content (1, the
// error naming the file and key); --version with the blobs' versions and build ids; the event
// log of a whole visit on stderr (state changes, the visit with its legs and duration, boot and
// stop), with the journal's priority prefix when JOURNAL_STREAM names stderr but no journal
// answers; the report's blobs; still no allocation in ticks.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <regex>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ApplianceCheckConfig, TheSimBoardAndTheDefaultContentPass) {
  const ApplianceRun run = run_command(kAppliance + " --check-config " + kSimBoard + " --content " + kContent);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("config OK"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("destinations planned"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("map v"), std::string::npos) << run.output;
}

TEST(ApplianceCheckConfig, ABadKeyIsNamedWithItsFile) {
  const auto dir = scratch_dir("check-config-bad-key");
  std::string board = slurp(kSimBoard);
  board.replace(board.find("fps = 30"), 8, "fsp = 30");
  std::ofstream(dir / "board.toml") << board;
  const ApplianceRun run =
      run_command(kAppliance + " --check-config " + (dir / "board.toml").string() + " --content " + kContent);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find((dir / "board.toml").string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("loop.fsp"), std::string::npos) << run.output;
}

TEST(ApplianceCheckConfig, AMissingBoardAndDamagedContentFail) {
  EXPECT_EQ(run_command(kAppliance + " --check-config /nonexistent/board.toml --content " + kContent).exit_code, 1);
  const auto dir = scratch_dir("check-config-damaged");
  std::filesystem::copy_file(std::filesystem::path(kContent) / "motion.blob", dir / "motion.blob");
  std::string map = slurp(std::filesystem::path(kContent) / "map.blob");
  map.resize(map.size() - 100);  // cut short: its header's size no longer matches
  std::ofstream(dir / "map.blob", std::ios::binary) << map;
  const ApplianceRun run = run_command(kAppliance + " --check-config " + kSimBoard + " --content " + dir.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("map.blob"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("config OK"), std::string::npos) << run.output;
}

TEST(ApplianceVersion, SaysTheBlobsVersionsAndBuildIds) {
  const ApplianceRun run = run_command(kAppliance + " --version --content " + kContent);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::regex blob_line(R"((motion|map)\.blob v[0-9]+ build ([0-9a-f]{32}))");
  int blobs = 0;
  for (std::sregex_iterator m(run.output.begin(), run.output.end(), blob_line), end; m != end; ++m, ++blobs)
    EXPECT_NE((*m)[2].str(), std::string(32, '0')) << (*m)[1] << ": a build id of zeros";
  EXPECT_EQ(blobs, 2) << run.output;
}

class ApplianceEventLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = scratch_dir("event-log");
    log_ = new std::string;
    report_ = new nlohmann::json;
    // stderr into a file whose device:inode JOURNAL_STREAM names: the appliance takes stderr for
    // the journal's stream and sends to the journal; here no journal answers (no journald in CI),
    // so each line comes to stderr with its priority as the "<N>" prefix.
    const std::string err = (dir / "stderr.txt").string();
    std::ofstream(err).close();
    struct stat st {};
    ASSERT_EQ(stat(err.c_str(), &st), 0);
    journal_ = !std::filesystem::exists("/run/systemd/journal/socket");
    const std::string stream = std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
    const ApplianceRun run =
        run_command("{ JOURNAL_STREAM=" + stream + " " + kAppliance + " --board " + kSimBoard + " --content " +
                    kContent + " --scenario " + kScenarios + "/library-by-buttons.toml --fast --json " +
                    (dir / "report.json").string() + " 2>>" + err + "; }");
    exit_code_ = run.exit_code;
    *log_ = slurp(err);
    *report_ = read_json(dir / "report.json");
  }
  static void TearDownTestSuite() {
    delete log_;
    delete report_;
  }
  static int count(const std::string& needle) {
    int n = 0;
    for (std::size_t at = log_->find(needle); at != std::string::npos; at = log_->find(needle, at + 1)) ++n;
    return n;
  }
  static inline std::string* log_ = nullptr;
  static inline nlohmann::json* report_ = nullptr;
  static inline int exit_code_ = -1;
  static inline bool journal_ = false;  // true: no journal here, the fallback lines are checked
};

TEST_F(ApplianceEventLog, TheRunSucceedsWithoutAllocatingInTicks) {
  ASSERT_EQ(exit_code_, 0) << *log_;
  EXPECT_EQ((*report_)["heap_allocations_in_ticks"].get<int>(), 0);
  EXPECT_EQ((*report_)["log_events_dropped"].get<int>(), 0);
}

TEST_F(ApplianceEventLog, TheVisitIsLoggedOnceWithItsLegsAndDuration) {
  if (!journal_) GTEST_SKIP() << "journald runs here: the lines went to the journal";
  EXPECT_EQ(count("<6>guide-appliance: booted on content motion v"), 1) << *log_;
  EXPECT_EQ(count("<5>guide-appliance: guide on the wall, ready for visitors"), 1) << *log_;
  for (const char* state : {"greet", "select", "explain", "farewell", "attract"})
    EXPECT_GE(count(std::string("<6>guide-appliance: state ") + state + "\n"), 1) << state << "\n" << *log_;
  EXPECT_EQ(count("<6>guide-appliance: visit: explaining the way to "), 1) << *log_;
  const std::regex ended(
      R"(<6>guide-appliance: visit ended: .+ \([0-9]+\), ([0-9]+) of ([0-9]+) legs explained, completed, ([0-9.]+) s)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(*log_, m, ended)) << *log_;
  EXPECT_EQ(m[1], m[2]);
  EXPECT_GT(std::stod(m[3]), 1.0);
  EXPECT_EQ(count("<6>guide-appliance: stopping after "), 1) << *log_;
}

TEST_F(ApplianceEventLog, NothingIsLoggedPerTick) {
  const int ticks = (*report_)["ticks"].get<int>();
  int lines = 0;
  for (char c : *log_) lines += c == '\n';
  EXPECT_LT(lines, 40) << "over " << ticks << " ticks:\n" << *log_;
}

TEST_F(ApplianceEventLog, TheReportCarriesTheBlobsVersionsAndBuildIds) {
  for (const char* blob : {"motion", "map"}) {
    const auto& b = (*report_)["content"][blob];
    EXPECT_GE(b["content_version"].get<int>(), 1) << blob;
    const std::string id = b["build_id"].get<std::string>();
    EXPECT_EQ(id.size(), 32u) << blob;
    EXPECT_NE(id, std::string(32, '0')) << blob;
  }
}

}  // namespace
}  // namespace kiosk::testing
