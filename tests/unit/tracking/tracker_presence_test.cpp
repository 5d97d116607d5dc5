// Presence with hysteresis and the choice among several people, on sim depth frames.
#include <gtest/gtest.h>

#include "sim_scene.hpp"

namespace kiosk::tracking {
namespace {

using hal::sim::PathKey;
using test::Frame;

TEST(TrackerPresence, EmptyRoomNeverShowsAnyone) {
  test::run_scene(test::scene({}), 10.0, [](const Frame& f) {
    EXPECT_FALSE(f.estimate.seen) << "t = " << f.t_s;
    EXPECT_FALSE(f.estimate.present) << "t = " << f.t_s;
    EXPECT_EQ(f.estimate.people_seen, 0) << "t = " << f.t_s;
  });
}

TEST(TrackerPresence, ShortGlimpseDoesNotMakePresence) {
  const auto scenario = test::scene({test::walker({{1.0, {0.8f, 1.2f}}, {1.3, {0.8f, 1.2f}}})});
  bool ever_seen = false;
  test::run_scene(scenario, 4.0, [&](const Frame& f) {
    ever_seen = ever_seen || f.estimate.seen;
    EXPECT_FALSE(f.estimate.present) << "t = " << f.t_s;
  });
  EXPECT_TRUE(ever_seen);
}

TEST(TrackerPresence, BriefOcclusionDoesNotDropPresence) {
  // The visitor stands at the board, vanishes for a second (someone walked through the
  // camera's view), is back, and leaves at 8 s.
  const auto scenario = test::scene({test::walker({{1.0, {0.8f, 1.2f}}, {4.0, {0.8f, 1.2f}}}),
                                     test::walker({{5.0, {0.8f, 1.2f}}, {8.0, {0.8f, 1.2f}}})});
  test::run_scene(scenario, 11.0, [&](const Frame& f) {
    if (f.t_s > 1.0 + 0.5 + 0.1 && f.t_s < 8.0) {
      EXPECT_TRUE(f.estimate.present) << "t = " << f.t_s;
    }
    if (f.t_s > 4.1 && f.t_s < 4.9) {
      EXPECT_FALSE(f.estimate.seen) << "t = " << f.t_s;
    }
    if (f.t_s < 1.0 + 0.5 - 0.05) {
      EXPECT_FALSE(f.estimate.present) << "t = " << f.t_s;
    }
    if (f.t_s > 8.0 + 1.5 + 0.1) {
      EXPECT_FALSE(f.estimate.present) << "t = " << f.t_s;
    }
  });
}

TEST(TrackerPresence, OfTwoPeopleTheOneNearestTheBoardIsTheVisitor) {
  const auto scenario = test::scene({test::walker({{1.0, {1.3f, 1.9f}}, {4.0, {1.3f, 1.9f}}}),
                                     test::walker({{1.0, {0.3f, 1.1f}}, {4.0, {0.3f, 1.1f}}}, 1.6f)});
  test::run_scene(scenario, 3.9, [&](const Frame& f) {
    if (f.t_s < 2.0) return;
    EXPECT_EQ(f.estimate.people_seen, 2) << "t = " << f.t_s;
    EXPECT_NEAR(f.estimate.position_world_m.x(), 0.3f, 0.05f) << "t = " << f.t_s;
    EXPECT_NEAR(f.estimate.position_world_m.z(), 1.1f, 0.05f) << "t = " << f.t_s;
    EXPECT_TRUE(f.estimate.present);
    EXPECT_FALSE(f.estimate.at_image_edge);
  });
}

TEST(TrackerPresence, SomeoneOutsideTheZoneIsSeenButNotTheVisitor) {
  const auto scenario = test::scene({test::walker({{1.0, {2.3f, 2.9f}}, {4.0, {2.3f, 2.9f}}})});
  test::run_scene(scenario, 3.9, [&](const Frame& f) {
    if (f.t_s < 1.5) return;
    EXPECT_EQ(f.estimate.people_seen, 1) << "t = " << f.t_s;
    EXPECT_FALSE(f.estimate.seen) << "t = " << f.t_s;
    EXPECT_FALSE(f.estimate.present) << "t = " << f.t_s;
  });
}

TEST(TrackerPresence, VisitorHalfOutOfTheImageIsSeenAndFlagged) {
  // At z = 1.0 m the camera's view ends near x = -0.6 and x = 1.8.
  const auto scenario = test::scene({test::walker({{1.0, {-0.7f, 1.0f}}, {4.0, {-0.7f, 1.0f}}})});
  test::run_scene(scenario, 2.0, [&](const Frame& f) {
    if (f.t_s < 1.5) return;
    EXPECT_TRUE(f.estimate.seen) << "t = " << f.t_s;
    EXPECT_TRUE(f.estimate.at_image_edge) << "t = " << f.t_s;
    EXPECT_NEAR(f.estimate.position_world_m.x(), -0.7f, 0.2f);
  });
}

TEST(TrackerPresence, SomeoneLearntAsBackgroundIsFoundOnceTheyMoveAndComeBack) {
  // Standing there from t = 0, the visitor is part of the learnt background; they step away
  // at 2 s (the old spot is relearnt from the farther readings) and come back at 5 s.
  const auto scenario = test::scene({test::walker({{0.0, {0.8f, 1.2f}},
                                                   {2.0, {0.8f, 1.2f}},
                                                   {3.0, {1.6f, 2.2f}},
                                                   {4.0, {1.6f, 2.2f}},
                                                   {5.0, {0.8f, 1.2f}},
                                                   {8.0, {0.8f, 1.2f}}})});
  test::run_scene(scenario, 7.9, [&](const Frame& f) {
    if (f.t_s < 1.0) {
      EXPECT_FALSE(f.estimate.seen) << "t = " << f.t_s;
    }
    if ((f.t_s > 3.6 && f.t_s < 4.0) || f.t_s > 5.6) {
      Eigen::Vector2f truth;
      ASSERT_TRUE(hal::sim::person_floor_at(scenario.people[0], f.t_s, &truth));
      ASSERT_TRUE(f.estimate.seen) << "t = " << f.t_s;
      EXPECT_EQ(f.estimate.people_seen, 1) << "t = " << f.t_s;
      EXPECT_NEAR(f.estimate.position_world_m.x(), truth.x(), 0.05f) << "t = " << f.t_s;
      EXPECT_NEAR(f.estimate.position_world_m.z(), truth.y(), 0.05f) << "t = " << f.t_s;
    }
  });
}

TEST(TrackerPresence, FrameOfTheWrongSizeIsCountedAndSeesNobody) {
  auto tracker = Tracker::create({}, DepthIntrinsics{}, test::board_sensor_pose());
  ASSERT_TRUE(tracker);
  const std::vector<std::uint16_t> small(100, 1000);
  DepthImageView view{1, 0, DepthIntrinsics{}, small};
  EXPECT_FALSE(tracker->update(view).seen);
  EXPECT_EQ(tracker->rejected_frames(), 1u);
}

TEST(TrackerPresence, BadSettingsAreRefusedByName) {
  TrackerSettings s;
  s.presence_on_s = -1;
  auto tracker = Tracker::create(s, DepthIntrinsics{}, test::board_sensor_pose());
  ASSERT_FALSE(tracker);
  EXPECT_EQ(tracker.error().message, "tracking.presence_on_s: must be >= 0");
}

}  // namespace
}  // namespace kiosk::tracking
