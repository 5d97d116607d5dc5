// Facing the visitor: the chest's forward within 45° of the visitor's head, the head aimed at
// the face; a body turned away, a head turned aside, a visitor off to the side.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "eval/facing.hpp"
#include "test_skeleton.hpp"

namespace kiosk::eval {
namespace {

constexpr float kPi = static_cast<float>(M_PI);

struct Figure {
  Skeleton skeleton = testing::small_human();  // faces +z, out of the wall
  std::vector<Eigen::Quaternionf> local, rotations;
  std::vector<Eigen::Vector3f> positions;
  Figure() {
    local.assign(skeleton.joint_count(), Eigen::Quaternionf::Identity());
    rotations = local;
    positions.resize(skeleton.joint_count());
  }
  // Turned by `yaw` about the vertical (all of it, at the hips), head by `head_yaw` on top.
  void pose(float yaw, float head_yaw = 0) {
    local[0] = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY());
    local[*skeleton.find("Head")] = Eigen::AngleAxisf(head_yaw, Eigen::Vector3f::UnitY());
    local_to_model(skeleton, PoseView{{0, 0.9f, 0.3f}, local}, positions, rotations);
  }
};

TEST(BodyFacing, FacesAVisitorInFrontWithHeadOnTheFace) {
  Figure f;
  auto facing = BodyFacing::make(f.skeleton);
  ASSERT_TRUE(facing) << facing.error().message;
  f.pose(0);
  Eigen::Vector3f head = f.positions[facing->head()];
  Eigen::Vector3f visitor(0, head.y(), 2.0f);  // straight out, at the guide's eye height
  EXPECT_NEAR(facing->chest_angle_deg(f.positions, f.rotations, visitor), 0.0f, 0.1f);
  EXPECT_NEAR(facing->head_angle_deg(f.positions, f.rotations, visitor), 0.0f, 0.1f);
  EXPECT_TRUE(facing->faces(f.positions, f.rotations, visitor));
}

TEST(BodyFacing, ABodyTurnedAwayDoesNot) {
  Figure f;
  auto facing = BodyFacing::make(f.skeleton);
  ASSERT_TRUE(facing);
  Eigen::Vector3f visitor(0, 1.55f, 2.0f);
  f.pose(kPi);  // its back to the visitor, face to the wall
  EXPECT_NEAR(facing->chest_angle_deg(f.positions, f.rotations, visitor), 180.0f, 0.1f);
  EXPECT_FALSE(facing->faces(f.positions, f.rotations, visitor));
  f.pose(kPi / 2);  // in profile
  EXPECT_NEAR(facing->chest_angle_deg(f.positions, f.rotations, visitor), 90.0f, 0.5f);
  EXPECT_FALSE(facing->faces(f.positions, f.rotations, visitor));
}

TEST(BodyFacing, HalfTurnedChestWithTheHeadOnTheVisitorFaces) {
  Figure f;
  auto facing = BodyFacing::make(f.skeleton);
  ASSERT_TRUE(facing);
  // Chest 40° off, head turned the remaining 40° onto a visitor straight out: faces.
  f.pose(40 * kPi / 180, -40 * kPi / 180);
  Eigen::Vector3f head = f.positions[facing->head()];
  Eigen::Vector3f visitor(head.x(), head.y(), head.z() + 2.0f);
  EXPECT_NEAR(facing->chest_angle_deg(f.positions, f.rotations, visitor), 40.0f, 1.0f);
  EXPECT_LT(facing->head_angle_deg(f.positions, f.rotations, visitor), 1.0f);
  EXPECT_TRUE(facing->faces(f.positions, f.rotations, visitor));
  // The same chest with the head looking along it (40° beside the face): the gaze is off.
  f.pose(40 * kPi / 180, 0);
  EXPECT_FALSE(facing->faces(f.positions, f.rotations, visitor));
  // Chest 50° off, head on the face: the chest is beyond the 45° limit.
  f.pose(50 * kPi / 180, -50 * kPi / 180);
  EXPECT_FALSE(facing->faces(f.positions, f.rotations, visitor));
}

TEST(BodyFacing, RefusesASkeletonWithoutAHead) {
  Skeleton s = testing::small_human();
  for (auto& n : s.names)
    if (n.rfind("Head", 0) == 0) n = "Top" + n.substr(4);
  EXPECT_FALSE(BodyFacing::make(s));
}

}  // namespace
}  // namespace kiosk::eval
