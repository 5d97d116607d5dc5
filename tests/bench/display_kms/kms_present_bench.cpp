// What the KMS path adds per frame over the offscreen one, on the host with the kernel faked
// (issue 18: <= 0.3 ms CPU and 0 allocations per frame): KmsPresenter::present() = hotplug
// check, GBM lock/release, the flip request, waiting for and handling the flip event.
//   BM_PresentFake        the state machine over FakeKmsIo (no syscalls)
//   BM_PresentSyscalls    the same with the kernel's part stood in by real syscalls on
//                         eventfds: request_flip writes (the ioctl), wait_flip polls + reads
//                         (poll + drmHandleEvent's read), the hotplug check polls (udev fd)
//   BM_PresentMissed      every flip still pending: each frame waits and is dropped
//   BM_PresentOutage      the connector unplugged: frames swapped, locked and dropped
// The counter allocs_per_frame counts operator new calls inside the timed loop.
#include <benchmark/benchmark.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fake_kms_io.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "hal/display_kms/kms_presenter.hpp"

namespace kiosk::hal::kms {
namespace {

using testing::bochs_like_device;
using testing::FakeKmsIo;

// FakeKmsIo with the kernel's per-frame syscalls stood in by eventfd traffic.
class SyscallKmsIo final : public KmsIo {
 public:
  SyscallKmsIo() : flip_fd_(eventfd(0, EFD_NONBLOCK)), udev_fd_(eventfd(0, EFD_NONBLOCK)) {}
  ~SyscallKmsIo() override {
    close(flip_fd_);
    close(udev_fd_);
  }
  Status swap_buffers() override { return fake.swap_buffers(); }
  Result<ScanoutBuffer> lock_front_buffer() override { return fake.lock_front_buffer(); }
  void release_buffer(ScanoutBuffer b) override { fake.release_buffer(b); }
  int request_flip(std::uint32_t fb_id) override {
    const std::uint64_t one = 1;
    if (write(flip_fd_, &one, sizeof one) != sizeof one) return -5;
    return fake.request_flip(fb_id);
  }
  int wait_flip(int timeout_ms, std::int64_t* completed_ns) override {
    pollfd p{flip_fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) == 1) {
      std::uint64_t value = 0;
      if (read(flip_fd_, &value, sizeof value) != sizeof value) return -5;
    }
    return fake.wait_flip(timeout_ms, completed_ns);
  }
  int take_hotplug_events() override {
    pollfd p{udev_fd_, POLLIN, 0};
    (void)poll(&p, 1, 0);
    return fake.take_hotplug_events();
  }
  std::int64_t now_ns() override { return fake.now_ns(); }
  Result<Device> probe() override { return fake.probe(); }
  int modeset(const OutputChoice& c, std::uint32_t fb) override { return fake.modeset(c, fb); }
  int set_master() override { return fake.set_master(); }

  FakeKmsIo fake;

 private:
  int flip_fd_, udev_fd_;
};

OutputChoice bochs_output() { return *pick_output(bochs_like_device(), "", {}); }

void run_frames(benchmark::State& state, KmsIo& io, KmsPresenter& presenter) {
  for (int i = 0; i < 10; ++i) (void)presenter.present();  // modeset + warm-up
  namespace counter = firmware::alloc_counter;
  const auto before = counter::count();
  counter::count_all_threads(true);
  std::int64_t frames = 0;
  for (auto _ : state) {
    Status s = presenter.present();
    if (!s) {
      state.SkipWithError(s.error().message.c_str());
      break;
    }
    ++frames;
  }
  counter::count_all_threads(false);
  (void)io;
  const auto allocations = static_cast<double>(counter::count() - before);
  state.counters["allocs_per_frame"] = frames > 0 ? allocations / static_cast<double>(frames) : 0;
  state.counters["flips_missed"] = static_cast<double>(presenter.stats().flips_missed);
  state.counters["dropped_outage"] = static_cast<double>(presenter.stats().frames_dropped_outage);
}

void BM_PresentFake(benchmark::State& state) {
  FakeKmsIo io;
  io.device = bochs_like_device();
  KmsPresenter presenter(io, bochs_output(), {});
  run_frames(state, io, presenter);
}

void BM_PresentSyscalls(benchmark::State& state) {
  SyscallKmsIo io;
  io.fake.device = bochs_like_device();
  KmsPresenter presenter(io, bochs_output(), {});
  run_frames(state, io, presenter);
}

void BM_PresentMissed(benchmark::State& state) {
  FakeKmsIo io;
  io.device = bochs_like_device();
  KmsPresenter presenter(io, bochs_output(), {});
  (void)presenter.present();
  (void)presenter.present();
  io.flips_complete = false;
  run_frames(state, io, presenter);
}

void BM_PresentOutage(benchmark::State& state) {
  FakeKmsIo io;
  io.device = bochs_like_device();
  KmsPresenter presenter(io, bochs_output(), {});
  (void)presenter.present();
  io.device.connectors[0].connected = false;
  io.pending_hotplug = 1;
  run_frames(state, io, presenter);
}

BENCHMARK(BM_PresentFake);
BENCHMARK(BM_PresentSyscalls);
BENCHMARK(BM_PresentMissed);
BENCHMARK(BM_PresentOutage);

}  // namespace
}  // namespace kiosk::hal::kms
