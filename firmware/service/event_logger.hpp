// EventLogger: the appliance's log, off the tick. The tick thread hands fixed-size LogEvents
// to post(), which copies one into a bounded lock-free ring (core/spsc_queue.hpp) and returns: it never
// blocks, never allocates, and a full ring drops the event and counts it (said later as an
// events-dropped line). Other threads (boot, update agent, workers) use post_from_any_thread(),
// which takes a lock and may allocate, so never from the tick. The logger's own thread drains
// both every few milliseconds, formats (log_catalog) and writes to the sink.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "core/spsc_queue.hpp"
#include "firmware/service/log_event.hpp"
#include "firmware/service/log_sink.hpp"

namespace kiosk::firmware {

class EventLogger {
 public:
  static constexpr std::size_t kQueueCapacity = 256;

  explicit EventLogger(std::shared_ptr<LogSink> sink);
  ~EventLogger();  // stop()
  EventLogger(const EventLogger&) = delete;
  EventLogger& operator=(const EventLogger&) = delete;

  // The tick thread only (one producer). False when the event was dropped.
  bool post(const LogEvent& event) noexcept;
  // Any thread but the tick's.
  void post_from_any_thread(const LogEvent& event);
  // Everything posted so far is written, then the thread ends. Idempotent.
  void stop();
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  void run();
  bool drain();  // true when something was written

  std::shared_ptr<LogSink> sink_;
  SpscQueue<LogEvent, kQueueCapacity> tick_events_;
  std::atomic<std::uint64_t> dropped_{0};
  std::uint64_t dropped_said_ = 0;  // logger thread only
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<LogEvent> other_events_;  // under mutex_
  bool stopping_ = false;              // under mutex_
  std::thread thread_;
};

}  // namespace kiosk::firmware
