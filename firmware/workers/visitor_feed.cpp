#include "firmware/workers/visitor_feed.hpp"

#include <chrono>

namespace kiosk::firmware {

Result<std::unique_ptr<VisitorFeed>> VisitorFeed::create(hal::DepthSource& source,
                                                         const tracking::TrackerSettings& settings) {
  auto tracker = tracking::Tracker::create(settings, source.intrinsics(), source.pose());
  if (!tracker) return tracker.error();
  return std::unique_ptr<VisitorFeed>(new VisitorFeed(source, std::move(*tracker)));
}

VisitorFeed::VisitorFeed(hal::DepthSource& source, tracking::Tracker tracker)
    : source_(&source), tracker_(std::move(tracker)) {
  image_.allocate(source.intrinsics());
}

VisitorFeed::~VisitorFeed() { stop(); }

Status VisitorFeed::track(std::int64_t now_ns, std::int64_t deadline_ns) {
  auto got = source_->read_frame(now_ns, deadline_ns, image_);
  if (!got) return got.error();
  if (!*got) return {};
  const auto t0 = std::chrono::steady_clock::now();
  const tracking::VisitorEstimate& e = tracker_.update(image_.view());
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  last_track_us_.store(us, std::memory_order_relaxed);
  if (us > max_track_us_.load(std::memory_order_relaxed)) max_track_us_.store(us, std::memory_order_relaxed);
  frames_.fetch_add(1, std::memory_order_relaxed);
  VisitorSnapshot s{
      true, e.present, e.people_seen, e.position_world_m.x(), e.position_world_m.z(), image_.timestamp_ns};
  (void)queue_.push(s);  // a full queue drops this frame: the tick only wants the newest anyway
  return {};
}

Status VisitorFeed::run_once(std::int64_t now_ns) { return track(now_ns, now_ns); }

void VisitorFeed::start_worker(hal::Clock& clock) {
  running_ = true;
  worker_ = std::thread([this, &clock] {
    constexpr std::int64_t kFrameNs = 33'333'333;  // the sensor's 30 Hz; a real one paces itself
    std::int64_t next = clock.now_ns();
    while (running_.load(std::memory_order_relaxed)) {
      if (!track(clock.now_ns(), clock.now_ns() + 4 * kFrameNs)) errors_.fetch_add(1, std::memory_order_relaxed);
      next += kFrameNs;
      if (clock.now_ns() > next) next = clock.now_ns();
      clock.sleep_until_ns(next);
    }
  });
}

void VisitorFeed::stop() {
  running_ = false;
  if (worker_.joinable()) worker_.join();
}

const VisitorSnapshot& VisitorFeed::latest() {
  while (auto s = queue_.pop()) latest_ = *s;
  return latest_;
}

}  // namespace kiosk::firmware
