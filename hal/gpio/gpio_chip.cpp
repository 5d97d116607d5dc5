#include "hal/gpio/gpio_chip.hpp"

#include <dirent.h>

#include <cerrno>
#include <functional>
#include <cstring>
#include <set>

namespace kiosk::hal::gpio {
namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string line_key(const GpioChipConfig& config, const GpioLineConfig& line) {
  return config.config_key + ".line " + quoted(line.key);
}

std::string describe_line(const GpioLineConfig& line) {
  return line.offset ? "line " + std::to_string(*line.offset) : "line " + quoted(line.name);
}

// Every GPIO chip in /dev, opened in turn (libgpiod 1.6's own iterator does the same with
// scandir); `visit` returns true to keep the chip and stop.
ChipHandle find_chip(const std::function<bool(gpiod_chip*)>& visit) {
  DIR* dev = opendir("/dev");
  if (!dev) return nullptr;
  ChipHandle kept;
  while (dirent* entry = readdir(dev)) {
    if (std::strncmp(entry->d_name, "gpiochip", 8) != 0) continue;
    ChipHandle chip(gpiod_chip_open((std::string("/dev/") + entry->d_name).c_str()));
    if (chip && visit(chip.get())) {
      kept = std::move(chip);
      break;
    }
  }
  closedir(dev);
  return kept;
}

std::string present_chips() {
  std::string list;
  find_chip([&list](gpiod_chip* chip) {
    list += (list.empty() ? "" : ", ") + describe_chip(chip);
    return false;
  });
  return list.empty() ? "none" : list;
}

int request_flags(const GpioLineConfig& line) {
  int flags = line.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  switch (line.bias) {
    case Bias::as_is:
      break;
    case Bias::disable:
      flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
      break;
    case Bias::pull_up:
      flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
      break;
    case Bias::pull_down:
      flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
      break;
  }
  return flags;
}

Result<gpiod_line*> find_line(gpiod_chip* chip, const GpioChipConfig& config, const GpioLineConfig& line) {
  gpiod_line* found =
      line.offset ? gpiod_chip_get_line(chip, *line.offset) : gpiod_chip_find_line(chip, line.name.c_str());
  if (found) return found;
  const std::string why =
      line.offset ? "the chip has " + std::to_string(gpiod_chip_num_lines(chip)) + " lines" : "no line of that name";
  return make_error(line_key(config, line) + ": no " + describe_line(line) + " on " + describe_chip(chip) + " (" + why +
                    ")");
}

Error request_error(gpiod_chip* chip, const GpioChipConfig& config, const GpioLineConfig& line, gpiod_line* l,
                    int err) {
  const std::string where = line_key(config, line) + ": " + describe_line(line) + " on " + describe_chip(chip);
  if (err == EBUSY) {
    gpiod_line_update(l);
    const char* holder = gpiod_line_consumer(l);
    return make_error(where + " is in use by " +
                      (holder && *holder ? quoted(holder) : "the kernel (no consumer name)"));
  }
  if (err == EINVAL && line.bias != Bias::as_is)
    return make_error(where + ": the kernel refused the request (bias needs Linux >= 5.5; try bias = \"as-is\")");
  return make_error(where + ": request failed: " + std::strerror(err));
}

}  // namespace

std::string describe_chip(gpiod_chip* chip) {
  return std::string(gpiod_chip_name(chip)) + " [" + gpiod_chip_label(chip) + "]";
}

Result<ChipHandle> open_chip(const GpioChipConfig& config) {
  const std::string& c = config.chip;
  errno = 0;
  gpiod_chip* chip = nullptr;
  if (c.front() == '/') {
    chip = gpiod_chip_open(c.c_str());
  } else {
    chip = gpiod_chip_open(("/dev/" + c).c_str());
    if (!chip && errno == ENOENT)
      chip = find_chip([&c](gpiod_chip* candidate) { return c == gpiod_chip_label(candidate); }).release();
  }
  if (chip) return ChipHandle(chip);
  const int err = errno;
  const std::string key = config.config_key + ".chip: ";
  if (err == EACCES || err == EPERM)
    return make_error(key + quoted(c) + ": permission denied (the service user needs the gpio group)");
  if (err != 0 && err != ENOENT && err != ENODEV) return make_error(key + quoted(c) + ": " + std::strerror(err));
  return make_error(key + "no GPIO chip " + quoted(c) + " (by path, /dev name or label; present: " + present_chips() +
                    ")");
}

Result<std::vector<gpiod_line*>> request_lines(gpiod_chip* chip, const GpioChipConfig& config, Direction direction,
                                               const std::vector<bool>& initial_outputs) {
  std::vector<gpiod_line*> lines;
  for (std::size_t i = 0; i < config.lines.size(); ++i) {
    const GpioLineConfig& line = config.lines[i];
    auto found = find_line(chip, config, line);
    if (!found) return found.error();
    const int flags = request_flags(line);
    errno = 0;
    const int rc = direction == Direction::output
                       ? gpiod_line_request_output_flags(*found, config.consumer.c_str(), flags,
                                                         i < initial_outputs.size() && initial_outputs[i] ? 1 : 0)
                       : gpiod_line_request_both_edges_events_flags(*found, config.consumer.c_str(), flags);
    if (rc != 0) return request_error(chip, config, line, *found, errno);
    lines.push_back(*found);
  }
  return lines;
}

Status validate(const GpioChipConfig& config) {
  if (config.chip.empty())
    return make_error(config.config_key + ".chip: empty (a path, a /dev name or the chip's label)");
  std::set<std::string> keys;
  for (const GpioLineConfig& line : config.lines) {
    if (line.key.empty()) return make_error(config.config_key + ".line: a line without a name");
    if (!keys.insert(line.key).second) return make_error(line_key(config, line) + ": named twice");
    if (line.offset.has_value() == !line.name.empty())
      return make_error(line_key(config, line) + ": give exactly one of offset and chip_line (the line's name)");
  }
  return {};
}

}  // namespace kiosk::hal::gpio
