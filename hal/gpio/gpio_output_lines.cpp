#include "hal/gpio/gpio_output_lines.hpp"

#include <cerrno>
#include <cstring>

namespace kiosk::hal::gpio {

GpioOutputLines::GpioOutputLines(GpioChipConfig config) : config_(std::move(config)) {
  for (const GpioLineConfig& l : config_.lines) names_.push_back(l.key);
  wanted_.assign(config_.lines.size(), false);
  written_.assign(config_.lines.size(), false);
}

Result<std::unique_ptr<GpioOutputLines>> GpioOutputLines::open(GpioChipConfig config) {
  if (Status ok = validate(config); !ok) return ok.error();
  for (const GpioLineConfig& l : config.lines)
    if (l.bias != Bias::as_is) return make_error(config.config_key + ".line \"" + l.key + "\": bias is for inputs");
  std::unique_ptr<GpioOutputLines> lines(new GpioOutputLines(std::move(config)));
  if (Status ok = lines->connect(); !ok) return ok.error();
  return lines;
}

Status GpioOutputLines::connect() {
  auto chip = open_chip(config_);
  if (!chip) return chip.error();
  // Requested at the levels asked for so far: a reopened chip comes back as the guide left it.
  auto requested = request_lines(chip->get(), config_, Direction::output, wanted_);
  if (!requested) return requested.error();
  chip_ = std::move(*chip);
  lines_ = std::move(*requested);
  written_ = wanted_;
  link_.connected = true;
  return {};
}

Status GpioOutputLines::lose(std::int64_t now_ns, const std::string& why) {
  link_.connected = false;
  ++link_.losses;
  link_.last_error = config_.config_key + ".chip " + config_.chip + ": lost (" + why + "); retrying";
  link_.next_retry_ns = now_ns + config_.retry_interval_ns;
  lines_.clear();
  chip_.reset();
  return make_error(link_.last_error);
}

Status GpioOutputLines::set(std::size_t line, bool on, std::int64_t now_ns) {
  if (line >= wanted_.size()) return make_error(config_.config_key + ": no output line " + std::to_string(line));
  wanted_[line] = on;
  if (!link_.connected) {
    if (now_ns < link_.next_retry_ns) return {};
    if (Status ok = connect(); !ok) {
      link_.last_error = ok.error().message;
      link_.next_retry_ns = now_ns + config_.retry_interval_ns;
      return {};  // already reported when it was lost
    }
    ++link_.reconnects;
    return {};
  }
  if (written_[line] == on) return {};
  if (gpiod_line_set_value(lines_[line], on ? 1 : 0) != 0)
    return lose(now_ns, "writing " + names_[line] + ": " + std::strerror(errno));
  written_[line] = on;
  return {};
}

}  // namespace kiosk::hal::gpio
