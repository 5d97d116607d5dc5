#include "hal/gpio/gpio_input_lines.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace kiosk::hal::gpio {
namespace {

std::int64_t to_ns(const timespec& ts) { return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec; }

constexpr short kHangUp = POLLERR | POLLHUP | POLLNVAL;
constexpr std::size_t kReadBatch = 16;   // events per read(); libgpiod's own limit
constexpr std::size_t kHeldEdges = 256;  // read and not yet handed out

// Lines are read one after another: merge them into time order, keeping each line's own order.
// An insertion sort: stable, in place (std::stable_sort takes a heap buffer), and the spans
// are a few edges long.
void sort_by_time(std::span<LineEvent> edges) {
  for (std::size_t i = 1; i < edges.size(); ++i) {
    const LineEvent e = edges[i];
    std::size_t j = i;
    for (; j > 0 && edges[j - 1].timestamp_ns > e.timestamp_ns; --j) edges[j] = edges[j - 1];
    edges[j] = e;
  }
}

}  // namespace

GpioInputLines::GpioInputLines(GpioChipConfig config) : config_(std::move(config)) {
  for (const GpioLineConfig& l : config_.lines) names_.push_back(l.key);
  fds_.resize(config_.lines.size());
  active_.assign(config_.lines.size(), 0);
  // Read edges, and the synthetic ones (boot levels, releases on a loss: two per line at most).
  held_.reserve(kHeldEdges + 2 * config_.lines.size());
}

Result<std::unique_ptr<GpioInputLines>> GpioInputLines::open(GpioChipConfig config, std::int64_t now_ns) {
  if (Status ok = validate(config); !ok) return ok.error();
  std::unique_ptr<GpioInputLines> lines(new GpioInputLines(std::move(config)));
  if (Status ok = lines->connect(now_ns); !ok) return ok.error();
  return lines;
}

Status GpioInputLines::connect(std::int64_t now_ns) {
  auto chip = open_chip(config_);
  if (!chip) return chip.error();
  auto requested = request_lines(chip->get(), config_, Direction::input_both_edges);
  if (!requested) return requested.error();
  link_.levels_unknown_at_open = 0;
  for (std::size_t i = 0; i < requested->size(); ++i) {
    gpiod_line* line = (*requested)[i];
    fds_[i] = {gpiod_line_event_get_fd(line), POLLIN, 0};
    // A line already active (someone standing there at boot) is reported as an edge now.
    const int level = gpiod_line_get_value(line);
    if (level < 0) ++link_.levels_unknown_at_open;
    if (level == 1 && !active_[i]) hold({now_ns, static_cast<std::uint16_t>(i), true});
  }
  chip_ = std::move(*chip);
  link_.connected = true;
  return {};
}

void GpioInputLines::hold(const LineEvent& e) {
  if (held_.size() == held_.capacity()) return;  // never grows (see the constructor)
  held_.push_back(e);
  active_[e.line] = e.active;
}

void GpioInputLines::lose(std::int64_t now_ns, const std::string& why) {
  link_.connected = false;
  ++link_.losses;
  link_.last_error = config_.config_key + ".chip " + config_.chip + ": lost (" + why + "); retrying";
  link_.next_retry_ns = now_ns + config_.retry_interval_ns;
  chip_.reset();  // closes the chip and every line fd
  for (std::size_t i = 0; i < active_.size(); ++i)
    if (active_[i]) hold({now_ns, static_cast<std::uint16_t>(i), false});
}

void GpioInputLines::read_ready(std::int64_t now_ns) {
  if (::poll(fds_.data(), fds_.size(), 0) <= 0) return;
  for (std::size_t i = 0; i < fds_.size(); ++i) {
    const short revents = fds_[i].revents;
    if (!(revents & POLLIN)) {
      if (revents & kHangUp) return lose(now_ns, "line " + names_[i] + " hung up");
      continue;
    }
    const std::size_t room = kHeldEdges - std::min(kHeldEdges, held_.size());
    if (room == 0) return;  // the rest waits in the kernel's queue
    gpiod_line_event events[kReadBatch];
    const int got =
        gpiod_line_event_read_fd_multiple(fds_[i].fd, events, static_cast<unsigned>(std::min(room, kReadBatch)));
    if (got < 0) return lose(now_ns, "reading line " + names_[i] + ": " + std::strerror(errno));
    for (int k = 0; k < got; ++k)
      hold({to_ns(events[k].ts), static_cast<std::uint16_t>(i), events[k].event_type == GPIOD_LINE_EVENT_RISING_EDGE});
  }
}

std::size_t GpioInputLines::hand_out(std::int64_t now_ns, std::span<LineEvent> out) {
  sort_by_time(held_);
  std::size_t n = 0;
  while (n < out.size() && n < held_.size() && held_[n].timestamp_ns <= now_ns) {
    out[n] = held_[n];
    ++n;
  }
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

Result<std::size_t> GpioInputLines::poll(std::int64_t now_ns, std::span<LineEvent> out) {
  if (!link_.connected && now_ns >= link_.next_retry_ns) {
    if (Status ok = connect(now_ns); ok) {
      ++link_.reconnects;
    } else {
      link_.last_error = ok.error().message;
      link_.next_retry_ns = now_ns + config_.retry_interval_ns;
    }
  }
  if (link_.connected) read_ready(now_ns);
  return hand_out(now_ns, out);
}

}  // namespace kiosk::hal::gpio
