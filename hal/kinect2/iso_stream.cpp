#include "hal/kinect2/iso_stream.hpp"

#include <time.h>

#include <chrono>

namespace kiosk::hal::kinect2 {

namespace {

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::string submit_failure(const std::string& name, int rc) {
  std::string msg = name + ": submitting a depth transfer failed (" + libusb_error_name(rc) + ")";
  if (rc == LIBUSB_ERROR_NO_MEM) msg += "; usbfs memory limit: raise usbcore.usbfs_memory_mb (256)";
  return msg;
}

}  // namespace

Result<std::unique_ptr<IsoStream>> IsoStream::create(libusb_context* context, libusb_device_handle* handle,
                                                     const IsoPoolSettings& settings, PacketSink sink,
                                                     std::string name) {
  if (settings.transfers < 1 || settings.packets_per_transfer < 1 || settings.packets_per_transfer > 128 ||
      settings.packet_bytes < 1 || settings.packet_bytes > 49152)
    return make_error(name + ": iso pool settings out of range");
  auto s = std::unique_ptr<IsoStream>(new IsoStream());
  s->context_ = context;
  s->handle_ = handle;
  s->settings_ = settings;
  s->sink_ = std::move(sink);
  s->name_ = std::move(name);
  const std::size_t per_transfer =
      static_cast<std::size_t>(settings.packets_per_transfer) * static_cast<std::size_t>(settings.packet_bytes);
  s->buffer_.resize(per_transfer * static_cast<std::size_t>(settings.transfers));
  for (int i = 0; i < settings.transfers; ++i) {
    libusb_transfer* t = libusb_alloc_transfer(settings.packets_per_transfer);
    if (!t) return make_error(s->name_ + ": cannot allocate a depth transfer");
    libusb_fill_iso_transfer(t, handle, 0x84, s->buffer_.data() + per_transfer * static_cast<std::size_t>(i),
                             static_cast<int>(per_transfer), settings.packets_per_transfer, &IsoStream::on_transfer,
                             s.get(), 1000);
    libusb_set_iso_packet_lengths(t, static_cast<unsigned>(settings.packet_bytes));
    s->transfers_.push_back(t);
  }
  return s;
}

IsoStream::~IsoStream() {
  stop_events();
  // After cancel_all() and libusb_close() nothing refers to the transfers any more.
  for (libusb_transfer* t : transfers_) libusb_free_transfer(t);
}

Status IsoStream::start() {
  cancelling_ = false;
  for (libusb_transfer* t : transfers_) {
    const int rc = libusb_submit_transfer(t);
    if (rc != 0) {
      if (rc == LIBUSB_ERROR_NO_DEVICE) gone_ = true;
      cancel_all(std::chrono::milliseconds(1000));
      return make_error(submit_failure(name_, rc));
    }
    in_flight_.fetch_add(1);
  }
  run_events_ = true;
  events_ = std::thread([this] { event_loop(); });
  return {};
}

void IsoStream::event_loop() {
  while (run_events_.load(std::memory_order_acquire)) {
    if (const int stall = stall_ms_.exchange(0); stall > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(stall));
    timeval tv{0, 100'000};
    libusb_handle_events_timeout_completed(context_, &tv, nullptr);
  }
}

void IsoStream::stop_events() {
  run_events_ = false;
  if (events_.joinable()) events_.join();
}

bool IsoStream::cancel_all(std::chrono::milliseconds timeout) {
  cancelling_ = true;
  for (libusb_transfer* t : transfers_) libusb_cancel_transfer(t);
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (in_flight_.load() > 0 && std::chrono::steady_clock::now() < until) {
    if (events_.joinable()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    } else {
      timeval tv{0, 10'000};
      libusb_handle_events_timeout_completed(context_, &tv, nullptr);
    }
  }
  return in_flight_.load() == 0;
}

void LIBUSB_CALL IsoStream::on_transfer(libusb_transfer* t) { static_cast<IsoStream*>(t->user_data)->handle(t); }

void IsoStream::handle(libusb_transfer* t) {
  const std::int64_t cpu0 = thread_cpu_ns();
  if (t->status == LIBUSB_TRANSFER_NO_DEVICE) gone_ = true;
  if (t->status == LIBUSB_TRANSFER_COMPLETED) {
    completed_.fetch_add(1, std::memory_order_relaxed);
    for (int i = 0; i < t->num_iso_packets; ++i) {
      const libusb_iso_packet_descriptor& p = t->iso_packet_desc[i];
      const bool ok = p.status == LIBUSB_TRANSFER_COMPLETED;
      if (!ok) bad_packets_.fetch_add(1, std::memory_order_relaxed);
      const std::size_t n = std::min<std::size_t>(p.actual_length, static_cast<std::size_t>(settings_.packet_bytes));
      sink_({libusb_get_iso_packet_buffer_simple(t, static_cast<unsigned>(i)), n}, ok);
    }
  } else if (t->status != LIBUSB_TRANSFER_CANCELLED && t->status != LIBUSB_TRANSFER_NO_DEVICE) {
    failed_.fetch_add(1, std::memory_order_relaxed);
    sink_({}, false);  // the packets of this transfer are lost: the sub-image in progress is spoilt
  }
  bool resubmitted = false;
  if (!cancelling_.load(std::memory_order_acquire) && !gone_.load(std::memory_order_acquire)) {
    const int rc = libusb_submit_transfer(t);
    resubmitted = rc == 0;
    if (rc == LIBUSB_ERROR_NO_DEVICE) gone_ = true;
    if (rc != 0) resubmit_failures_.fetch_add(1, std::memory_order_relaxed);
  }
  if (!resubmitted) in_flight_.fetch_sub(1, std::memory_order_acq_rel);
  callback_cpu_ns_.fetch_add(thread_cpu_ns() - cpu0, std::memory_order_relaxed);
}

IsoCounters IsoStream::counters() const {
  return {completed_.load(), failed_.load(), resubmit_failures_.load(), bad_packets_.load()};
}

}  // namespace kiosk::hal::kinect2
