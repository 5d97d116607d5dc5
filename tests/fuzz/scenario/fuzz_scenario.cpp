// Fuzzes the scenario reader and what the sim builds from a scenario: any bytes give a
// Scenario or an Error, never a crash; a scenario that reads gives input edges that are sorted.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_input_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scenario = kiosk::hal::sim::parse_scenario(text, "fuzz.toml", "/nonexistent");
  if (!scenario) return 0;
  const std::vector<std::string> lines{"up", "down", "select", "back", "talk", "presence"};
  auto input = kiosk::hal::sim::SimInputLines::create(*scenario, lines);
  if (!input) return 0;
  const auto edges = (*input)->edges();
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].timestamp_ns < edges[i - 1].timestamp_ns) std::abort();
  return 0;
}
