#include "firmware/service/event_logger.hpp"

#include <chrono>

namespace kiosk::firmware {

// How long an event from the tick may wait in the ring before it is written.
constexpr auto kPollPeriod = std::chrono::milliseconds(20);

EventLogger::EventLogger(std::shared_ptr<LogSink> sink) : sink_(std::move(sink)) {
  thread_ = std::thread([this] { run(); });
}

EventLogger::~EventLogger() { stop(); }

bool EventLogger::post(const LogEvent& event) noexcept {
  if (tick_events_.push(event)) return true;
  dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void EventLogger::post_from_any_thread(const LogEvent& event) {
  {
    std::lock_guard lock(mutex_);
    other_events_.push_back(event);
  }
  wake_.notify_one();
}

void EventLogger::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

bool EventLogger::drain() {
  bool wrote = false;
  while (const std::optional<LogEvent> ticked = tick_events_.pop()) {
    sink_->write(format_event(*ticked));
    wrote = true;
  }
  LogEvent e;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (other_events_.empty()) break;
      e = other_events_.front();
      other_events_.pop_front();
    }
    sink_->write(format_event(e));
    wrote = true;
  }
  if (const std::uint64_t dropped = dropped_.load(std::memory_order_relaxed); dropped != dropped_said_) {
    LogEvent d;
    d.kind = LogKind::kEventsDropped;
    d.a = static_cast<std::int64_t>(dropped - dropped_said_);
    dropped_said_ = dropped;
    sink_->write(format_event(d));
    wrote = true;
  }
  return wrote;
}

void EventLogger::run() {
  for (;;) {
    bool stopping = false;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, kPollPeriod, [this] { return stopping_ || !other_events_.empty(); });
      stopping = stopping_;
    }
    drain();
    if (stopping) {
      drain();  // what came in while the last drain ran
      return;
    }
  }
}

}  // namespace kiosk::firmware
