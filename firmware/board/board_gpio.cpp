#include "firmware/board/board_gpio.hpp"

#include <cmath>

#include "hal/gpio/gpio_input_lines.hpp"
#include "hal/gpio/gpio_output_lines.hpp"

namespace kiosk::firmware {
namespace {

hal::gpio::Bias bias_of(const std::string& name) {
  if (name == "disable") return hal::gpio::Bias::disable;
  if (name == "pull-up") return hal::gpio::Bias::pull_up;
  if (name == "pull-down") return hal::gpio::Bias::pull_down;
  return hal::gpio::Bias::as_is;
}

hal::gpio::GpioLineConfig line_of(const std::string& key, const GpioWiring& w) {
  hal::gpio::GpioLineConfig l;
  l.key = key;
  if (w.offset >= 0) l.offset = static_cast<std::uint32_t>(w.offset);
  else l.name = w.chip_line;
  l.active_low = w.active_low;
  l.bias = bias_of(w.bias);
  return l;
}

hal::gpio::GpioChipConfig chip_of(const BoardConfig& c, const char* section, const std::string& chip) {
  hal::gpio::GpioChipConfig g;
  g.config_key = section;
  g.chip = chip;
  g.retry_interval_ns = static_cast<std::int64_t>(std::llround(c.gpio_retry_s * 1e9));
  return g;
}

Error named(const BoardConfig& c, const Error& e) { return make_error(c.source.string() + ": " + e.message); }

}  // namespace

Status open_gpio_inputs(Board& board, std::int64_t now_ns) {
  const BoardConfig& c = board.config;
  hal::gpio::GpioChipConfig g = chip_of(c, "input", c.input_chip);
  for (const InputLineConfig& l : c.lines) g.lines.push_back(line_of(l.name, l.gpio));
  auto lines = hal::gpio::GpioInputLines::open(std::move(g), now_ns);
  if (!lines) return named(c, lines.error());
  board.lines = std::move(*lines);
  return {};
}

Status open_gpio_outputs(Board& board) {
  const BoardConfig& c = board.config;
  hal::gpio::GpioChipConfig g = chip_of(c, "output", c.output_chip);
  for (const OutputLineConfig& o : c.outputs)
    g.lines.push_back(line_of(o.name, {o.gpio.offset, o.gpio.chip_line, o.gpio.active_low, "as-is"}));
  auto outputs = hal::gpio::GpioOutputLines::open(std::move(g));
  if (!outputs) return named(c, outputs.error());
  board.outputs = std::move(*outputs);
  return {};
}

}  // namespace kiosk::firmware
