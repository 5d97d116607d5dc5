// The body's shadow on the wall: capsules in front of known route polylines, the pointing arm
// excepted, an oblique projection, and the torso against the board's rectangle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "eval/body_projection.hpp"
#include "test_skeleton.hpp"

namespace kiosk::eval {
namespace {

// The test figure's model positions with every rotation given (identity: standing, arms down),
// its root at `root` (world metres; z is the distance out from the wall).
struct Pose {
  Skeleton skeleton = testing::small_human();
  std::vector<Eigen::Quaternionf> local, model_rotations;
  std::vector<Eigen::Vector3f> positions;
  Pose() {
    local.assign(skeleton.joint_count(), Eigen::Quaternionf::Identity());
    model_rotations = local;
    positions.resize(skeleton.joint_count());
  }
  int joint(const char* name) const { return *skeleton.find(name); }
  void place(const Eigen::Vector3f& root) {
    local_to_model(skeleton, PoseView{root, local}, positions, model_rotations);
  }
};

std::vector<Eigen::Vector2f> samples(std::vector<Eigen::Vector3f> polyline, float spacing = 0.01f) {
  std::vector<Eigen::Vector2f> out;
  sample_polyline(polyline, spacing, out);
  return out;
}

TEST(Stadium, CoversWithinItsRadiusOfTheSegment) {
  Stadium s{{0, 0}, {1, 0}, 0.1f};
  EXPECT_TRUE(covers(s, {0.5f, 0.09f}));
  EXPECT_FALSE(covers(s, {0.5f, 0.11f}));
  EXPECT_TRUE(covers(s, {1.05f, 0.0f}));    // the round cap
  EXPECT_FALSE(covers(s, {1.08f, 0.08f}));  // beyond the cap
}

TEST(Stadium, OverlapsARectangleByCrossingInsideOrWithinItsRadius) {
  Eigen::Vector2f lo(0, 0), hi(1, 1);
  EXPECT_TRUE(overlaps({{0.5f, 0.5f}, {0.6f, 0.5f}, 0.01f}, lo, hi));  // inside
  EXPECT_TRUE(overlaps({{-1, 0.5f}, {2, 0.5f}, 0.01f}, lo, hi));       // through it
  EXPECT_TRUE(overlaps({{1.05f, -1}, {1.05f, 2}, 0.06f}, lo, hi));     // beside, radius reaches
  EXPECT_FALSE(overlaps({{1.05f, -1}, {1.05f, 2}, 0.04f}, lo, hi));    // beside, does not
  EXPECT_FALSE(overlaps({{1.1f, 1.1f}, {2, 2}, 0.1f}, lo, hi));        // off the corner (0.141 > 0.1)
}

TEST(WallProjection, ObliqueDirectionShiftsTheShadow) {
  Eigen::Vector2f straight = project_onto_wall({0.2f, 1.0f, 0.5f}, {0, 0, -1});
  EXPECT_NEAR(straight.x(), 0.2f, 1e-6f);
  EXPECT_NEAR(straight.y(), 1.0f, 1e-6f);
  // Light from the upper right at 45°: a point 0.5 m out lands 0.5 m lower and to the left.
  Eigen::Vector2f oblique = project_onto_wall({0.2f, 1.0f, 0.5f}, Eigen::Vector3f(-1, -1, -1).normalized());
  EXPECT_NEAR(oblique.x(), -0.3f, 1e-5f);
  EXPECT_NEAR(oblique.y(), 0.5f, 1e-5f);
}

TEST(BodyProjection, ATorsoInFrontOfALineCoversItsWidthOfIt) {
  Pose pose;
  pose.place({0, 0.9f, 0.3f});  // hips at 0.9 m, 30 cm out from the wall; chest at 1.35 m
  auto body = BodyProjection::make(pose.skeleton, pose.joint("RightElbow"));
  ASSERT_TRUE(body) << body.error().message;
  body->project(pose.positions);
  // A 2 m line at belly height, across the body: the torso's capsule (radius about 0.12 m at
  // 1.70 m, scaled to this 1.70 m figure) covers roughly its width of it, no more than the
  // shoulders' span with the arms beside it.
  std::vector<Eigen::Vector2f> line = samples({{-1, 1.1f, 0}, {1, 1.1f, 0}});
  float share = body->covered_share(line);
  EXPECT_GT(share, 0.2f / 2.0f);
  EXPECT_LT(share, 0.5f / 2.0f);
  // The same line 1.5 m to the side is not covered at all; one above the head neither.
  EXPECT_EQ(body->covered_share(samples({{1.5f, 1.1f, 0}, {3, 1.1f, 0}})), 0.0f);
  EXPECT_EQ(body->covered_share(samples({{-1, 2.0f, 0}, {1, 2.0f, 0}})), 0.0f);
  // A vertical line down the body's middle is covered from the head to the hips and below.
  EXPECT_GT(body->covered_share(samples({{0, 0.9f, 0}, {0, 1.6f, 0}})), 0.99f);
  // Markers: a disc behind the chest is covered whole, one beside the body not.
  std::vector<Eigen::Vector2f> marker;
  sample_disc({0, 1.3f}, 0.026f, marker);
  EXPECT_EQ(marker.size(), 17u);
  EXPECT_EQ(body->covered_share(marker), 1.0f);
  marker.clear();
  sample_disc({0.6f, 1.3f}, 0.026f, marker);
  EXPECT_EQ(body->covered_share(marker), 0.0f);
}

TEST(BodyProjection, ThePointingArmFromTheElbowOutIsExcepted) {
  Pose pose;
  // The right arm straight out to the figure's right (−x), horizontal: the upper arm covers the
  // first 0.32 m beyond the shoulder, the forearm, hand and finger the next ~0.4 m.
  pose.local[pose.joint("RightShoulder")] = Eigen::AngleAxisf(-static_cast<float>(M_PI) / 2, Eigen::Vector3f::UnitZ());
  pose.place({0, 0.9f, 0.3f});
  Eigen::Vector3f shoulder = pose.positions[pose.joint("RightShoulder")];
  Eigen::Vector3f elbow = pose.positions[pose.joint("RightElbow")];
  ASSERT_NEAR(elbow.y(), shoulder.y(), 1e-4f);
  ASSERT_LT(elbow.x(), shoulder.x() - 0.3f);
  float y = shoulder.y();
  std::vector<Eigen::Vector2f> forearm_line = samples({{elbow.x() - 0.08f, y, 0}, {elbow.x() - 0.3f, y, 0}});
  std::vector<Eigen::Vector2f> upper_arm_line = samples({{shoulder.x() - 0.08f, y, 0}, {elbow.x() + 0.08f, y, 0}});

  auto excepting = BodyProjection::make(pose.skeleton, pose.joint("RightElbow"));
  auto counting = BodyProjection::make(pose.skeleton, -1);
  ASSERT_TRUE(excepting && counting);
  excepting->project(pose.positions);
  counting->project(pose.positions);
  EXPECT_EQ(excepting->covered_share(forearm_line), 0.0f);
  EXPECT_EQ(counting->covered_share(forearm_line), 1.0f);
  EXPECT_EQ(excepting->covered_share(upper_arm_line), 1.0f);
}

TEST(BodyProjection, TheTorsoOnTheBoardOrBesideIt) {
  Pose pose;
  auto body = BodyProjection::make(pose.skeleton, pose.joint("RightElbow"));
  ASSERT_TRUE(body);
  Eigen::Vector2f lo(0, 0.9f), hi(1.2f, 1.8f);  // the default board on the wall
  pose.place({0.6f, 0.9f, 0.3f});               // in front of its middle
  body->project(pose.positions);
  EXPECT_TRUE(body->torso_overlaps(lo, hi));
  pose.place({1.2f + 0.3f, 0.9f, 0.3f});  // beside it: the torso's 0.12–0.15 m radius stops short
  body->project(pose.positions);
  EXPECT_FALSE(body->torso_overlaps(lo, hi));
  // Beside it but seen along an oblique direction that throws the shadow onto it.
  body->project(pose.positions, Eigen::Vector3f(-1, 0, -1).normalized());
  EXPECT_TRUE(body->torso_overlaps(lo, hi));
}

TEST(BodyProjection, RefusesAFigureThatIsNotStanding) {
  Skeleton flat = testing::small_human();
  for (auto& o : flat.rest_offsets) o *= 0.01f;  // centimetres read as metres
  EXPECT_FALSE(BodyProjection::make(flat, -1));
}

}  // namespace
}  // namespace kiosk::eval
