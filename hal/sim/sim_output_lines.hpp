// SimOutputLines: hal::OutputLines of the sim board. Nothing is lit; every change of a line is
// recorded (time, line, level) for the appliance report and the tests. The record is allocated
// at construction (`capacity` changes); changes past it are counted, not stored.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hal/output_lines.hpp"

namespace kiosk::hal::sim {

struct OutputChange {
  std::int64_t at_ns = 0;
  std::uint16_t line = 0;
  bool on = false;
};

class SimOutputLines final : public OutputLines {
 public:
  explicit SimOutputLines(std::span<const std::string> line_names, std::size_t capacity = 4096);

  std::span<const std::string> names() const override { return names_; }
  Status set(std::size_t line, bool on, std::int64_t now_ns) override;
  bool level(std::size_t line) const override { return line < levels_.size() && levels_[line]; }

  std::span<const OutputChange> changes() const { return changes_; }
  std::uint64_t changes_dropped() const { return dropped_; }
  // Total time line `line` was on up to now_ns.
  std::int64_t on_time_ns(std::size_t line, std::int64_t now_ns) const;

 private:
  std::vector<std::string> names_;
  std::vector<char> levels_;
  std::vector<OutputChange> changes_;
  std::uint64_t dropped_ = 0;
};

}  // namespace kiosk::hal::sim
