// The appliance on the sim board, as a whole: boot to the first frame (first_frame_ms, target
// ≤ 300), and 10,000 ticks in --fast mode over eight scripted visits to eight destinations,
// reporting per stage the share of ticks within its budget (target: 100 % for every stage but
// render and present) and the p99. Runs build/bin/guide-appliance; the numbers come from its
// report. Counters, never assertions.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

const std::string kAppliance = std::string(KIOSK_BIN_DIR) + "/guide-appliance";
const std::string kBoard = std::string(KIOSK_SOURCE_DIR) + "/board/sim/board.toml";
const std::string kContent = std::string(KIOSK_BUILD_DIR) + "/data";

// Visit k (40 s each): walk up, greet, k presses of "down", select, watch, leave.
std::string visits_scenario(int visits) {
  std::ostringstream s;
  s << "[scenario]\nname = \"bench-visits\"\nduration_s = " << 40 * visits + 4 << "\n";
  for (int k = 0; k < visits; ++k) {
    const double t0 = 40.0 * k;
    s << "[[person]]\nname = \"visitor\"\npath = [ { at_s = " << t0 + 0.5
      << ", x = 3.0, z = 3.2 }, { at_s = " << t0 + 3.5 << ", x = 0.1, z = 1.5 }, { at_s = " << t0 + 30
      << ", x = 0.1, z = 1.5 }, { at_s = " << t0 + 34 << ", x = -2.6, z = 3.4 } ]\n";
    s << "[[level]]\nat_s = " << t0 + 3.6 << "\nline = \"presence\"\nactive = true\n";
    for (int i = 0; i < k; ++i) s << "[[press]]\nat_s = " << t0 + 8 + 0.4 * i << "\nline = \"down\"\nchatter = 2\n";
    s << "[[press]]\nat_s = " << t0 + 8.5 + 0.4 * k << "\nline = \"select\"\nchatter = 2\n";
    s << "[[level]]\nat_s = " << t0 + 32 << "\nline = \"presence\"\nactive = false\n";
  }
  return s.str();
}

nlohmann::json run(const std::string& args) {
  const auto dir = std::filesystem::path(KIOSK_BUILD_DIR) / "bench-out" / "appliance";
  std::filesystem::create_directories(dir);
  const auto report = dir / "report.json";
  std::filesystem::remove(report);
  const std::string cmd = kAppliance + " --board " + kBoard + " --content " + kContent + " " + args + " --json " +
                          report.string() + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  std::ifstream in(report);
  return nlohmann::json::parse(in, nullptr, false);
}

std::string write_scenario(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(KIOSK_BUILD_DIR) / "bench-out" / "appliance" / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

void BM_BootToFirstFrame(benchmark::State& state) {
  const std::string scenario = write_scenario("one-visit.toml", visits_scenario(1));
  double sum = 0;
  int n = 0;
  for (auto _ : state) {
    const nlohmann::json r = run("--scenario " + scenario + " --fast --seconds 0.5");
    if (r.is_discarded() || r.is_null()) return state.SkipWithError("guide-appliance failed");
    sum += r["first_frame_ms"].get<double>();
    ++n;
  }
  state.counters["first_frame_ms"] = sum / n;
}
BENCHMARK(BM_BootToFirstFrame)->Iterations(5)->Unit(benchmark::kMillisecond);

void BM_TenThousandTicks(benchmark::State& state) {
  const std::string scenario = write_scenario("eight-visits.toml", visits_scenario(8));
  for (auto _ : state) {
    const nlohmann::json r = run("--scenario " + scenario + " --fast --seconds 333.4");
    if (r.is_discarded() || r.is_null()) return state.SkipWithError("guide-appliance failed");
    state.counters["ticks"] = r["ticks"].get<double>();
    state.counters["visits"] = static_cast<double>(r["visits"].size());
    state.counters["heap_allocations_in_ticks"] = r["heap_allocations_in_ticks"].get<double>();
    for (const auto& [stage, s] : r["stages"].items()) {
      const double samples = s["samples"].get<double>();
      state.counters[stage + "_within_budget_share"] = samples > 0 ? 1.0 - s["over_budget"].get<double>() / samples : 0;
      state.counters[stage + "_p99_us"] = s["p99_us"].get<double>();
    }
  }
}
BENCHMARK(BM_TenThousandTicks)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
