// SimInputLines: hal::InputLines played from a scenario. Every press and level change becomes
// raw edges at construction (with chatter: `chatter` extra bounces, chatter_ms apart, after
// each edge), sorted by time; poll() hands out those up to now_ns and never allocates.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/input_lines.hpp"
#include "hal/sim/scenario.hpp"

namespace kiosk::hal::sim {

class SimInputLines final : public InputLines {
 public:
  // `line_names`: the board config's lines, in index order. A scenario line name not among
  // them is an error naming the scenario file and line.
  static Result<std::unique_ptr<SimInputLines>> create(const Scenario& scenario,
                                                       std::span<const std::string> line_names);

  std::span<const std::string> names() const override { return names_; }
  Result<std::size_t> poll(std::int64_t now_ns, std::span<LineEvent> out) override;

  // Every edge the scenario makes, oldest first (tests, logs).
  std::span<const LineEvent> edges() const { return edges_; }

 private:
  std::vector<std::string> names_;
  std::vector<LineEvent> edges_;
  std::size_t next_ = 0;
};

// The raw edges of one change of a line to `active` at at_s, bounces included.
void append_edges(double at_s, std::uint16_t line, bool active, int chatter, double chatter_ms,
                  std::vector<LineEvent>& out);

}  // namespace kiosk::hal::sim
