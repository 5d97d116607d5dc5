// Tracking benchmarks: Tracker::update on a 512 x 424 sim depth frame with one and two people
// (target <= 2 ms), and the sim depth camera's render of such a frame (needs < 33 ms for 30 fps).
#include <benchmark/benchmark.h>

#include <vector>

#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"
#include "tracking/tracker.hpp"

namespace {

using kiosk::hal::sim::Person;
using kiosk::hal::sim::Scenario;
using kiosk::hal::sim::SimDepthSource;
using namespace kiosk::tracking;

SensorPose board_pose() { return sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f); }

Scenario people_scene(int count) {
  Scenario s;
  s.source_name = "bench";
  const Eigen::Vector2f spots[] = {{0.8f, 1.2f}, {1.5f, 2.0f}, {-0.3f, 1.8f}};
  for (int i = 0; i < count; ++i) {
    Person p;
    p.path = {{1.0, spots[i]}, {100.0, spots[i]}};
    s.people.push_back(p);
  }
  return s;
}

// 60 frames: 30 of the empty room (learning) and 30 with the people, rendered once.
std::vector<DepthImage> frames(int people) {
  auto source = SimDepthSource::create(people_scene(people), DepthIntrinsics{}, board_pose());
  std::vector<DepthImage> out(60);
  for (int k = 0; k < 60; ++k) {
    out[static_cast<std::size_t>(k)].allocate(DepthIntrinsics{});
    (void)(*source)->read_frame(k * 33'333'333LL, 0, out[static_cast<std::size_t>(k)]);
  }
  return out;
}

void BM_TrackerUpdate(benchmark::State& state) {
  const auto images = frames(static_cast<int>(state.range(0)));
  auto tracker = Tracker::create({}, DepthIntrinsics{}, board_pose());
  for (int k = 0; k < 30; ++k) tracker->update(images[static_cast<std::size_t>(k)].view());
  std::size_t k = 30;
  std::int64_t t_ns = 30 * 33'333'333LL;
  int seen = 0;
  for (auto _ : state) {
    DepthImageView view = images[k].view();
    view.timestamp_ns = (t_ns += 33'333'333);
    seen += tracker->update(view).seen ? 1 : 0;
    k = k + 1 < images.size() ? k + 1 : 30;
  }
  state.counters["seen_share"] = static_cast<double>(seen) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TrackerUpdate)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_SimDepthRender(benchmark::State& state) {
  auto source = SimDepthSource::create(people_scene(static_cast<int>(state.range(0))), DepthIntrinsics{}, board_pose());
  DepthImage image;
  image.allocate(DepthIntrinsics{});
  std::int64_t t_ns = 2'000'000'000;
  for (auto _ : state) {
    (void)(*source)->read_frame(t_ns += 33'333'333, 0, image);
    benchmark::DoNotOptimize(image.depth_mm.data());
  }
}
BENCHMARK(BM_SimDepthRender)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
