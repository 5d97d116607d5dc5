#include "hal/gpio/gpio_input_lines.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace kiosk::hal::gpio {
namespace {

std::int64_t to_ns(const timespec& ts) { return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec; }

constexpr short kHangUp = POLLERR | POLLHUP | POLLNVAL;
constexpr unsigned kReadBatch = 16;  // events per read(); libgpiod's own limit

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
  pending_.reserve(2 * config_.lines.size());  // a boot edge and a release per line at most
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
    if (level == 1 && !active_[i]) push_pending({now_ns, static_cast<std::uint16_t>(i), true});
  }
  chip_ = std::move(*chip);
  link_.connected = true;
  return {};
}

bool GpioInputLines::push_pending(const LineEvent& e) {
  if (pending_.size() == pending_.capacity()) return false;  // never grows (see the constructor)
  pending_.push_back(e);
  active_[e.line] = e.active;
  return true;
}

void GpioInputLines::lose(std::int64_t now_ns, const std::string& why) {
  link_.connected = false;
  ++link_.losses;
  link_.last_error = config_.config_key + ".chip " + config_.chip + ": lost (" + why + "); retrying";
  link_.next_retry_ns = now_ns + config_.retry_interval_ns;
  chip_.reset();  // closes the chip and every line fd
  for (std::size_t i = 0; i < active_.size(); ++i)
    if (active_[i]) push_pending({now_ns, static_cast<std::uint16_t>(i), false});
}

std::size_t GpioInputLines::flush_pending(std::span<LineEvent> out) {
  const std::size_t n = std::min(out.size(), pending_.size());
  std::copy_n(pending_.begin(), n, out.begin());
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

std::size_t GpioInputLines::read_ready(std::int64_t now_ns, std::span<LineEvent> out) {
  if (::poll(fds_.data(), fds_.size(), 0) <= 0) return 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < fds_.size() && n < out.size(); ++i) {
    const short revents = fds_[i].revents;
    if (!(revents & POLLIN)) {
      if (revents & kHangUp) {
        lose(now_ns, "line " + names_[i] + " hung up");
        return n;
      }
      continue;
    }
    gpiod_line_event events[kReadBatch];
    const unsigned want = static_cast<unsigned>(std::min<std::size_t>(kReadBatch, out.size() - n));
    const int got = gpiod_line_event_read_fd_multiple(fds_[i].fd, events, want);
    if (got < 0) {
      lose(now_ns, "reading line " + names_[i] + ": " + std::strerror(errno));
      return n;
    }
    for (int k = 0; k < got; ++k) {
      const bool active = events[k].event_type == GPIOD_LINE_EVENT_RISING_EDGE;
      out[n++] = {to_ns(events[k].ts), static_cast<std::uint16_t>(i), active};
      active_[i] = active;
    }
  }
  sort_by_time(out.first(n));
  return n;
}

Result<std::size_t> GpioInputLines::poll(std::int64_t now_ns, std::span<LineEvent> out) {
  std::size_t n = flush_pending(out);
  if (!link_.connected && now_ns >= link_.next_retry_ns) {
    if (Status ok = connect(now_ns); ok) {
      ++link_.reconnects;
      n += flush_pending(out.subspan(n));
    } else {
      link_.last_error = ok.error().message;
      link_.next_retry_ns = now_ns + config_.retry_interval_ns;
    }
  }
  if (link_.connected) n += read_ready(now_ns, out.subspan(n));
  if (!link_.connected) n += flush_pending(out.subspan(n));  // releases of a loss just now
  return n;
}

}  // namespace kiosk::hal::gpio
