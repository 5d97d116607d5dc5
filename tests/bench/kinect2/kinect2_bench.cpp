// Google Benchmark: decode (filters off / both filters), frame assembly per frame, and the
// driver's CPU share at 30 fps (decode on the reading thread + the driver's packet callbacks in
// libusb's event thread; libusb's own polling is reported apart: umockdev's nodes are always
// writable, so under emulation libusb spins where the kernel would let it sleep).
#include <benchmark/benchmark.h>
#include <time.h>

#include "../../integration/kinect2/emulator_fixture.hpp"
#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"

namespace {

__attribute__((constructor)) void under_umockdev(int, char** argv, char**) {
  kiosk::hal::kinect2::emulator::ensure_umockdev_preload(argv);
}

using namespace kiosk::hal::kinect2;

struct Encoded {
  DeviceTables tables = make_synthetic_tables(21, "000000000021");
  RawFrame frame;
  Encoded() { RawFrameEncoder(tables).encode(test::room_with_people(tables), frame); }
};
const Encoded& encoded() {
  static const Encoded e;
  return e;
}

// A fixed scalar workload (4 M dependent xorshift steps) to divide the others by: the machine
// is shared, so a ratio to this in the same run says more than a time.
void BM_BaselineLoop(benchmark::State& state) {
  for (auto _ : state) {
    std::uint64_t v = 88172645463325252ull;
    for (int i = 0; i < 4'000'000; ++i) {
      v ^= v << 13;
      v ^= v >> 7;
      v ^= v << 17;
    }
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_BaselineLoop)->Unit(benchmark::kMillisecond);

void decode(benchmark::State& state, bool filters) {
  DecoderSettings s;
  s.bilateral_filter = s.edge_filter = filters;
  auto decoder = DepthDecoder::create(encoded().tables, s);
  std::vector<std::uint16_t> out(kPixels);
  for (auto _ : state) {
    DecodeStats st = decoder->decode(encoded().frame, out);
    benchmark::DoNotOptimize(st);
  }
}
void BM_DecodeFiltersOff(benchmark::State& state) { decode(state, false); }
void BM_DecodeBothFilters(benchmark::State& state) { decode(state, true); }
BENCHMARK(BM_DecodeFiltersOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeBothFilters)->Unit(benchmark::kMillisecond);

void BM_AssembleFrame(benchmark::State& state) {
  // One frame's packets as the sensor sends them (90 with data, the rest zero-length).
  std::vector<std::vector<std::uint8_t>> packets;
  IsoStreamWriter writer([](std::uint32_t, RawFrame& f) { f = encoded().frame; });
  std::vector<std::uint8_t> p(kIsoPacketBytes);
  while (writer.frames_started() < 2) {
    p.resize(kIsoPacketBytes);
    p.resize(writer.next_packet(p));
    if (writer.frames_started() == 1) packets.push_back(p);
  }
  FrameAssembler assembler;
  RawFrame spare;
  std::uint32_t sequence = 0;
  for (auto _ : state) {
    for (auto& packet : packets) {
      if (packet.size() == kSubImageWithFooterBytes - 8 * kIsoPacketBytes)
        store_u32(packet, packet.size() - kFooterBytes + kFooterSequence, sequence);
      if (assembler.push_packet(packet, true)) assembler.exchange(spare);
    }
    ++sequence;
  }
  state.counters["frames"] = static_cast<double>(assembler.counters().frames_complete);
}
BENCHMARK(BM_AssembleFrame)->Unit(benchmark::kMicrosecond);

std::int64_t process_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The emulated sensor: the static scene (encoded once), or people walking (options.scene_thread:
// rendered + encoded on the emulator's thread as the appliance test does).
std::unique_ptr<emulator::EmulatedKinect> make_sensor(bool moving) {
  if (!moving) return test::make_kinect();
  emulator::DeviceOptions o;
  o.scene_thread = true;
  const auto t0 = std::chrono::steady_clock::now();
  return std::make_unique<emulator::EmulatedKinect>(
      o, [tables = o.tables, t0](std::uint32_t, double, std::vector<std::uint16_t>& depth) {
        depth = test::room_with_people(tables,
                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      });
}

// 300 frames from the emulated sensor at 30 fps, read as the tracking worker does (decoded on
// the driver's depth worker).
void driver_at_30_fps(benchmark::State& state, bool moving) {
  for (auto _ : state) {
    auto kinect = make_sensor(moving);
    auto source = Kinect2DepthSource::open({});
    if (!source) {
      state.SkipWithError(source.error().message.c_str());
      return;
    }
    kiosk::tracking::DepthImage image;
    image.allocate((*source)->intrinsics());
    test::read_frames(**source, 5, std::chrono::seconds(3), image);  // warm up
    const Kinect2Stats before = (*source)->stats();
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t cpu0 = process_cpu_ns();
    const int got = test::read_frames(**source, 300, std::chrono::seconds(30), image);
    const double wall_ns = static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
    const double process_ns = static_cast<double>(process_cpu_ns() - cpu0);
    const Kinect2Stats after = (*source)->stats();
    const double driver_ns = static_cast<double>((after.decode_cpu_ns - before.decode_cpu_ns) +
                                                 (after.event_callback_cpu_ns - before.event_callback_cpu_ns));
    state.counters["frames"] = got;
    state.counters["fps"] = got / (wall_ns / 1e9);
    state.counters["driver_cpu_share"] = driver_ns / wall_ns;
    state.counters["decode_ms_per_frame"] =
        static_cast<double>(after.decode_cpu_ns - before.decode_cpu_ns) / 1e6 / std::max(1, got);
    state.counters["process_cpu_share_incl_emulator_and_libusb_polling"] = process_ns / wall_ns;
    state.counters["frames_incomplete"] =
        static_cast<double>(after.assembler.frames_incomplete - before.assembler.frames_incomplete);
    state.counters["frames_dropped_busy"] = static_cast<double>(after.frames_dropped_busy - before.frames_dropped_busy);
  }
}
void BM_DriverAt30Fps(benchmark::State& state) { driver_at_30_fps(state, false); }
void BM_DriverAt30FpsMovingScene(benchmark::State& state) { driver_at_30_fps(state, true); }
BENCHMARK(BM_DriverAt30Fps)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_DriverAt30FpsMovingScene)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
