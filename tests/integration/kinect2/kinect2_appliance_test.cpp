// The appliance's main visit (tests/scenarios/library-by-buttons.toml) on the sim board with
// its depth from the emulated Kinect v2 instead of the sim sensor: board.toml says
// [depth] backend = "kinect2"; the emulator's scene is the scenario's people rendered by the
// sim depth camera at the stream's time and encoded by the forward model; the appliance boots
// in this process (the emulator answers libusb here) and runs in real time. Same states as
// with the sim sensor: greet, select, explain, farewell, attract; the visit completes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "emulator_fixture.hpp"
#include "firmware/appliance.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"

namespace kiosk::hal::kinect2 {
namespace {

const std::string kScenario = std::string(KIOSK_SOURCE_DIR) + "/tests/scenarios/library-by-buttons.toml";

std::string kinect2_board(const std::filesystem::path& dir) {
  std::ifstream in(std::string(KIOSK_SOURCE_DIR) + "/board/sim/board.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string board = text.str();
  const std::string from = "[depth]\nbackend = \"sim\"";
  const auto at = board.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos)
    board.replace(at, from.size(), "[depth]\nbackend = \"kinect2\"\nserial = \"057120633647\"");
  const auto path = dir / "board.toml";
  std::ofstream(path) << board;
  return path.string();
}

// The scenario's t = 0 is the appliance's loop start (its start_ns, on CLOCK_MONOTONIC): the
// sim board's lines play the presses from there, and the emulator's scene follows the same
// origin (an empty room until the loop starts), so the visitor walks up as scripted while the
// depth frames stream in real time.
TEST(Kinect2Appliance, MainVisitWithDepthFromTheEmulatedKinect) {
  const auto dir = std::filesystem::path(KIOSK_BUILD_DIR) / "test-out" / "kinect2-appliance";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto scenario = hal::sim::load_scenario(kScenario);
  ASSERT_TRUE(scenario) << scenario.error().message;
  emulator::DeviceOptions o;
  o.scene_thread = true;  // the visitor moves: render + encode beside the USB side, as a sensor does
  const tracking::DepthIntrinsics in = test::intrinsics_of(o.tables);
  // board/sim/board.toml's mount.
  auto sim = hal::sim::SimDepthSource::create(*scenario, in,
                                              tracking::sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f));
  ASSERT_TRUE(sim) << sim.error().message;
  std::shared_ptr<hal::sim::SimDepthSource> camera = std::move(*sim);
  // The loop's start_ns, once the appliance tells it (until then: before the script, no one there).
  constexpr std::int64_t kNotStarted = std::numeric_limits<std::int64_t>::min();
  auto loop_start_ns = std::make_shared<std::atomic<std::int64_t>>(kNotStarted);
  emulator::EmulatedKinect kinect(
      o, [camera, loop_start_ns](std::uint32_t sequence, double, std::vector<std::uint16_t>& depth) {
        const std::int64_t origin = loop_start_ns->load();
        const double t_s = origin == kNotStarted ? -1.0 : static_cast<double>(test::mono_ns() - origin) * 1e-9;
        camera->render(t_s, sequence, depth);
      });
  firmware::ApplianceOptions options;
  options.board = kinect2_board(dir);
  options.content = std::string(KIOSK_BUILD_DIR) + "/data";
  options.scenario = kScenario;
  options.on_loop_start = [loop_start_ns](std::int64_t start_ns) { loop_start_ns->store(start_ns); };
  auto appliance = firmware::Appliance::boot(options, test::mono_ns());
  ASSERT_TRUE(appliance) << appliance.error().message;
  auto report = (*appliance)->run();
  ASSERT_TRUE(report) << report.error().message;
  std::vector<std::string> states;
  for (const auto& s : report->states) {
    states.emplace_back(firmware::state_name(s.state));
    std::printf("state %s at tick %llu\n", states.back().c_str(), static_cast<unsigned long long>(s.tick));
  }
  EXPECT_EQ(states, (std::vector<std::string>{"greet", "select", "explain", "farewell", "attract"}));
  ASSERT_EQ(report->visits.size(), 1u);
  EXPECT_TRUE(report->visits[0].completed);
  const firmware::Visit& visit = report->visits[0];
  const auto& map = (*appliance)->content().map.view();
  ASSERT_GE(visit.destination, 0) << "a destination chosen with the buttons";
  EXPECT_EQ(map.text(map.destinations()[static_cast<std::size_t>(visit.destination)].id), "library")
      << "three debounced presses of down from the top of the list";
  EXPECT_EQ(visit.legs_explained, visit.legs_total);
  EXPECT_GT(report->tracking_frames, 300u) << "depth frames tracked from the emulated sensor";
  // The visitor where the script puts them, seen in the Kinect's frames (ticks while they have
  // stood for half a second). The mean, not the maximum: on a loaded machine the first ticks
  // after the visitor stops still see a frame from their last steps (latency, not an error).
  const firmware::TrackingTruth& truth = report->tracking_truth;
  std::printf("tracked: %d samples, mean %.1f cm, max %.1f cm; overruns %llu, skipped periods %llu\n", truth.samples,
              truth.samples ? truth.error_sum_cm / truth.samples : 0.0, truth.error_max_cm,
              static_cast<unsigned long long>(report->overruns),
              static_cast<unsigned long long>(report->skipped_periods));
  EXPECT_GE(truth.samples, 100);
  EXPECT_LE(truth.error_sum_cm / std::max(truth.samples, 1), 8.0);
  EXPECT_EQ(report->depth_outages.count, 0u) << report->depth_outages.last_error;
  EXPECT_TRUE(report->depth_outages.connected);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
