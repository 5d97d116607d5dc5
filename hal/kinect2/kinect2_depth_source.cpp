#include "hal/kinect2/kinect2_depth_source.hpp"

#include <time.h>

namespace kiosk::hal::kinect2 {

namespace {

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

Kinect2DepthSource::Kinect2DepthSource(const Kinect2Settings& settings) : settings_(settings) {}

Result<std::unique_ptr<Kinect2DepthSource>> Kinect2DepthSource::open(const Kinect2Settings& settings) {
  auto source = std::unique_ptr<Kinect2DepthSource>(new Kinect2DepthSource(settings));
  if (auto s = source->connect(); !s) return s.error();
  return source;
}

Kinect2DepthSource::~Kinect2DepthSource() { disconnect("closed"); }

Status Kinect2DepthSource::connect() {
  auto context = UsbContext::create();
  if (!context) return context.error();
  auto sensor = UsbSensor::open(**context, settings_.serial);
  if (!sensor) return sensor.error();
  auto tables = (*sensor)->start();
  if (!tables) return tables.error();
  auto decoder = DepthDecoder::create(*tables, settings_.decoder);
  if (!decoder) return decoder.error();
  auto iso =
      IsoStream::create((*context)->get(), (*sensor)->handle(), settings_.pool,
                        [this](std::span<const std::uint8_t> d, bool ok) { on_packet(d, ok); }, (*sensor)->name());
  if (!iso) return iso.error();
  context_ = std::move(*context);
  sensor_ = std::move(*sensor);
  iso_ = std::move(*iso);
  tables_ = std::move(*tables);
  info_ = sensor_->info();
  decoder_ = std::make_unique<DepthDecoder>(std::move(*decoder));
  intrinsics_ = decoder_->intrinsics();
  assembler_.reset();
  {
    std::lock_guard lock(mutex_);
    fresh_ = false;
    decoded_fresh_ = false;
    last_frame_time_ = std::chrono::steady_clock::now();
  }
  have_anchor_ = false;
  if (settings_.decode_thread) start_decode_worker();
  if (auto s = iso_->start(); !s) {
    disconnect(s.error().message);
    return s;
  }
  connected_ = true;
  return {};
}

// The depth worker: the decoded buffers are sized once per connection (before streaming), so
// the loop allocates nothing.
void Kinect2DepthSource::start_decode_worker() {
  for (Decoded* d : {&decoded_work_, &decoded_ready_frame_, &decoded_taken_}) d->depth_mm.assign(kPixels, 0);
  {
    std::lock_guard lock(mutex_);
    stop_worker_ = false;
  }
  worker_ = std::thread([this] { decode_worker(); });
}

void Kinect2DepthSource::stop_decode_worker() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stop_worker_ = true;
  }
  frame_ready_.notify_all();
  worker_.join();
}

void Kinect2DepthSource::decode_worker() {
  std::unique_lock lock(mutex_);
  while (true) {
    frame_ready_.wait(lock, [this] { return fresh_ || stop_worker_; });
    if (stop_worker_) return;
    std::swap(ready_, decoding_);
    fresh_ = false;
    lock.unlock();
    const std::int64_t cpu0 = thread_cpu_ns();
    decoder_->decode(decoding_, decoded_work_.depth_mm);
    decoded_work_.device_timestamp = decoding_.device_timestamp;
    decode_cpu_ns_ += thread_cpu_ns() - cpu0;
    ++frames_decoded_;
    lock.lock();
    std::swap(decoded_work_, decoded_ready_frame_);
    if (decoded_fresh_) {
      ++dropped_busy_;
      ++dropped_unread_;
    }
    decoded_fresh_ = true;
    decoded_ready_.notify_one();
  }
}

// Teardown in the order libusb needs: transfers back (or given up on after an unplug), the
// stop sequence while the sensor is there, release + close, then the event thread and the
// transfers' memory, then the context.
void Kinect2DepthSource::disconnect(const std::string& why) {
  if (iso_) {
    if (iso_->gone() && sensor_) sensor_->mark_gone();
    const bool all_back = iso_->cancel_all(std::chrono::milliseconds(1000));
    if (!all_back && sensor_) sensor_->mark_gone();
    const IsoCounters c = iso_->counters();
    iso_before_.transfers_completed += c.transfers_completed;
    iso_before_.transfers_failed += c.transfers_failed;
    iso_before_.resubmit_failures += c.resubmit_failures;
    iso_before_.packets_bad_status += c.packets_bad_status;
    callback_cpu_before_ns_ += iso_->callback_cpu_ns();
  }
  if (sensor_) retries_before_ += sensor_->command_retries();
  sensor_.reset();
  if (iso_) iso_->stop_events();
  iso_.reset();
  stop_decode_worker();  // after the event thread: nothing hands it frames any more
  context_.reset();
  if (connected_) ++disconnects_;
  connected_ = false;
  gone_reason_ = why;
  std::lock_guard lock(mutex_);
  problem_ = why;
}

void Kinect2DepthSource::on_packet(std::span<const std::uint8_t> data, bool ok) {
  if (!assembler_.push_packet(data, ok)) return;
  std::lock_guard lock(mutex_);
  assembler_.exchange(ready_);
  if (fresh_) ++dropped_busy_;
  fresh_ = true;
  last_frame_time_ = std::chrono::steady_clock::now();
  frame_ready_.notify_one();
}

std::string Kinect2DepthSource::health_problem(std::chrono::steady_clock::time_point now) const {
  if (iso_->gone() || sensor_->gone()) return "sensor gone (unplugged?)";
  if (iso_->in_flight() == 0) return "no depth transfers left in flight";
  std::lock_guard lock(mutex_);
  if (now - last_frame_time_ > std::chrono::milliseconds(settings_.frame_timeout_ms))
    return "no depth frame for " + std::to_string(settings_.frame_timeout_ms) + " ms";
  return "";
}

std::int64_t Kinect2DepthSource::timestamp_of(std::uint32_t device_ticks, std::int64_t now_ns) {
  // Device ticks (0.125 ms, wrapping at 2^32) mapped into the caller's clock, re-anchored when
  // they drift more than a second from it (a restarted sensor, a simulated clock).
  if (have_anchor_) {
    ticks_since_anchor_ += static_cast<std::int32_t>(device_ticks - anchor_ticks_);
    anchor_ticks_ = device_ticks;
    const std::int64_t t = anchor_ns_ + ticks_since_anchor_ * kDeviceTickNs;
    if (t - now_ns < 1'000'000'000 && now_ns - t < 1'000'000'000) return t;
  }
  have_anchor_ = true;
  anchor_ns_ = now_ns;
  anchor_ticks_ = device_ticks;
  ticks_since_anchor_ = 0;
  return now_ns;
}

Result<bool> Kinect2DepthSource::read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) {
  const auto now = std::chrono::steady_clock::now();
  if (connected_) {
    if (std::string problem = health_problem(now); !problem.empty()) {
      disconnect(info_.serial.empty() ? problem : problem);
      next_retry_ = now + std::chrono::milliseconds(settings_.reconnect_interval_ms);
    }
  }
  if (!connected_) {
    if (now >= next_retry_) {
      next_retry_ = now + std::chrono::milliseconds(settings_.reconnect_interval_ms);
      if (auto s = connect(); s) {
        ++reconnects_;
      } else {
        gone_reason_ = s.error().message;
        std::lock_guard lock(mutex_);
        problem_ = gone_reason_;
      }
    }
    if (!connected_)
      return make_error("kinect2" + (info_.serial.empty() ? std::string() : " " + info_.serial) + ": sensor gone (" +
                        gone_reason_ + "); retrying every " + std::to_string(settings_.reconnect_interval_ms) + " ms");
  }
  if (out.depth_mm.size() != kPixels)
    return make_error("kinect2: read_frame into an image not allocated with intrinsics()");
  return settings_.decode_thread ? take_decoded(now_ns, deadline_ns, out) : decode_inline(now_ns, deadline_ns, out);
}

Result<bool> Kinect2DepthSource::take_decoded(std::int64_t now_ns, std::int64_t deadline_ns,
                                              tracking::DepthImage& out) {
  {
    std::unique_lock lock(mutex_);
    const auto wait = std::chrono::nanoseconds(std::max<std::int64_t>(0, deadline_ns - now_ns));
    if (!decoded_ready_.wait_for(lock, wait, [this] { return decoded_fresh_; })) return false;
    std::swap(decoded_ready_frame_, decoded_taken_);
    decoded_fresh_ = false;
  }
  std::copy(decoded_taken_.depth_mm.begin(), decoded_taken_.depth_mm.end(), out.depth_mm.begin());
  out.intrinsics = intrinsics_;
  out.sequence = ++frames_read_;
  out.timestamp_ns = timestamp_of(decoded_taken_.device_timestamp, now_ns);
  return true;
}

Result<bool> Kinect2DepthSource::decode_inline(std::int64_t now_ns, std::int64_t deadline_ns,
                                               tracking::DepthImage& out) {
  {
    std::unique_lock lock(mutex_);
    const auto wait = std::chrono::nanoseconds(std::max<std::int64_t>(0, deadline_ns - now_ns));
    if (!frame_ready_.wait_for(lock, wait, [this] { return fresh_; })) return false;
    std::swap(ready_, decoding_);
    fresh_ = false;
  }
  const std::int64_t cpu0 = thread_cpu_ns();
  decoder_->decode(decoding_, out.depth_mm);
  decode_cpu_ns_ += thread_cpu_ns() - cpu0;
  ++frames_decoded_;
  out.intrinsics = intrinsics_;
  out.sequence = ++frames_read_;
  out.timestamp_ns = timestamp_of(decoding_.device_timestamp, now_ns);
  return true;
}

bool Kinect2DepthSource::connected() const { return connected_.load(std::memory_order_relaxed); }

std::string Kinect2DepthSource::problem() const {
  if (connected()) return {};
  std::lock_guard lock(mutex_);
  return problem_;
}

void Kinect2DepthSource::stall_event_thread_once(std::chrono::milliseconds ms) {
  if (iso_) iso_->stall_events_once(ms);
}

Kinect2Stats Kinect2DepthSource::stats() const {
  Kinect2Stats s;
  s.assembler = assembler_.counters();
  s.iso = iso_before_;
  s.event_callback_cpu_ns = callback_cpu_before_ns_;
  if (iso_) {
    const IsoCounters c = iso_->counters();
    s.iso.transfers_completed += c.transfers_completed;
    s.iso.transfers_failed += c.transfers_failed;
    s.iso.resubmit_failures += c.resubmit_failures;
    s.iso.packets_bad_status += c.packets_bad_status;
    s.event_callback_cpu_ns += iso_->callback_cpu_ns();
  }
  s.frames_decoded = frames_decoded_.load();
  {
    std::lock_guard lock(mutex_);
    s.frames_dropped_busy = dropped_busy_;
    s.frames_dropped_unread = dropped_unread_;
  }
  s.disconnects = disconnects_;
  s.reconnects = reconnects_;
  s.command_retries = retries_before_ + (sensor_ ? sensor_->command_retries() : 0);
  s.decode_cpu_ns = decode_cpu_ns_.load();
  s.connected = connected_;
  s.last_error = gone_reason_;
  return s;
}

}  // namespace kiosk::hal::kinect2
