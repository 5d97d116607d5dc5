// The sensor going away and coming back as the appliance sees it: a reader thread reads frames
// as the tracking worker does, the test's "tick" runs the appliance's DepthSensorWatch every
// 33 ms on the backend's connected(). The emulated Kinect is unplugged, then replugged: one
// outage counted with its duration and reason, STATUS= says "depth sensor: lost" while it lasts
// and the usual line once it is back, frames flow again.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "emulator_fixture.hpp"
#include "firmware/report/depth_sensor_watch.hpp"

namespace kiosk::hal::kinect2 {
namespace {

using Clock = std::chrono::steady_clock;

class Ticks {
 public:
  explicit Ticks(const DepthSource& source) : source_(source), t0_(Clock::now()) {}
  // Ticks at 30 Hz until `done` or the timeout; returns whether done.
  template <class Done>
  bool run_until(Done done, std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
      const double now_s = std::chrono::duration<double>(Clock::now() - t0_).count();
      if (watch_.observe(source_, now_s, outages_))
        lines_.push_back(firmware::depth_status_line(watch_, outages_, "guide on the wall"));
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
    return false;
  }
  const firmware::DepthSensorWatch& watch() const { return watch_; }
  const firmware::DepthOutages& outages() const { return outages_; }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  const DepthSource& source_;
  Clock::time_point t0_;
  firmware::DepthSensorWatch watch_;
  firmware::DepthOutages outages_;
  std::vector<std::string> lines_;
};

TEST(Kinect2Outage, UnplugAndReplugAreCountedAndStatusSaysLostMeanwhile) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(5), image), 5);
  std::atomic<bool> stop{false};
  std::atomic<int> frames{0};
  std::thread reader([&] {
    tracking::DepthImage own;
    own.allocate((*source)->intrinsics());
    while (!stop) {
      const std::int64_t now = test::mono_ns();
      auto r = (*source)->read_frame(now, now + 100'000'000, own);
      if (r && *r) ++frames;
      if (!r) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  Ticks ticks(**source);
  EXPECT_FALSE(ticks.run_until([] { return false; }, std::chrono::milliseconds(300)));
  EXPECT_TRUE(ticks.lines().empty());
  kinect->unplug();
  const auto unplugged = Clock::now();
  EXPECT_TRUE(ticks.run_until([&] { return ticks.watch().down(); }, std::chrono::seconds(5)));
  ASSERT_EQ(ticks.lines().size(), 1u);
  EXPECT_EQ(ticks.lines()[0].rfind("depth sensor: lost", 0), 0u) << ticks.lines()[0];
  EXPECT_FALSE(ticks.outages().last_error.empty());
  EXPECT_FALSE(ticks.outages().connected);
  ticks.run_until([] { return false; }, std::chrono::milliseconds(1500));  // retried meanwhile
  EXPECT_TRUE(ticks.watch().down());
  kinect->replug();
  EXPECT_TRUE(ticks.run_until([&] { return !ticks.watch().down(); }, std::chrono::seconds(10)));
  const double down_at_most_s = std::chrono::duration<double>(Clock::now() - unplugged).count();
  const int frames_before = frames.load();
  ticks.run_until([&] { return frames.load() >= frames_before + 5; }, std::chrono::seconds(5));
  stop = true;
  reader.join();
  EXPECT_GE(frames.load(), frames_before + 5) << "frames flow again after the replug";
  const firmware::DepthOutages& o = ticks.outages();
  EXPECT_EQ(o.count, 1u);
  EXPECT_GT(o.total_s, 1.4);
  EXPECT_LE(o.total_s, down_at_most_s + 0.1);
  EXPECT_TRUE(o.connected);
  ASSERT_EQ(ticks.lines().size(), 2u);
  EXPECT_EQ(ticks.lines()[1], "guide on the wall");
  EXPECT_EQ((*source)->stats().disconnects, 1u);
}

// A backend that cannot lose its sensor (the default): never an outage.
TEST(Kinect2Outage, ABackendWithoutConnectedStateIsNeverDown) {
  struct Fixed final : DepthSource {
    tracking::DepthIntrinsics intrinsics() const override { return {}; }
    tracking::SensorPose pose() const override { return {}; }
    Result<bool> read_frame(std::int64_t, std::int64_t, tracking::DepthImage&) override { return false; }
  } fixed;
  firmware::DepthSensorWatch watch;
  firmware::DepthOutages outages;
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(watch.observe(fixed, i * 0.033, outages));
  watch.finish(fixed, 1.0, outages);
  EXPECT_EQ(outages.count, 0u);
  EXPECT_EQ(outages.total_s, 0.0);
  EXPECT_TRUE(outages.connected);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
