// Where the visitor is, from the depth sensor: a worker reads depth frames and runs the tracker
// on them, and hands each estimate to the tick through a lock-free single-producer single-
// consumer queue; the tick takes the newest one (tracking hand-off) and never waits. In --fast
// runs the same work is done inline, once per tick before it starts, so a simulated visit
// always tracks the same way.
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "core/spsc_queue.hpp"
#include "firmware/workers/visitor_snapshot.hpp"
#include "hal/clock.hpp"
#include "hal/depth_source.hpp"
#include "tracking/tracker.hpp"

namespace kiosk::firmware {

class VisitorFeed {
 public:
  static Result<std::unique_ptr<VisitorFeed>> create(hal::DepthSource& source,
                                                     const tracking::TrackerSettings& settings);
  ~VisitorFeed();

  // A worker thread reading frames on `clock` until stop().
  void start_worker(hal::Clock& clock);
  void stop();
  // --fast: one frame at now_ns, on the calling thread.
  Status run_once(std::int64_t now_ns);
  // The tick's side: the newest estimate since the last call (or the one before). No allocation.
  const VisitorSnapshot& latest();
  // Worker-side timing (each frame's tracker update), for the report.
  double last_track_us() const { return last_track_us_.load(std::memory_order_relaxed); }
  double max_track_us() const { return max_track_us_.load(std::memory_order_relaxed); }
  std::uint64_t frames() const { return frames_.load(std::memory_order_relaxed); }
  std::uint64_t errors() const { return errors_.load(std::memory_order_relaxed); }

 private:
  VisitorFeed(hal::DepthSource& source, tracking::Tracker tracker);
  Status track(std::int64_t now_ns, std::int64_t deadline_ns);

  hal::DepthSource* source_;
  tracking::Tracker tracker_;
  tracking::DepthImage image_;
  SpscQueue<VisitorSnapshot, 8> queue_;
  VisitorSnapshot latest_;
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<double> last_track_us_{0}, max_track_us_{0};
  std::atomic<std::uint64_t> frames_{0}, errors_{0};
};

}  // namespace kiosk::firmware
