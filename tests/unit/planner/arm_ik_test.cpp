// Fingertip IK: reaches reachable targets, stays inside the elbow's range when it cannot, keeps
// the captured pose at weight 0, and never lets the fingertip behind the wall plane.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/arm_chain.hpp"
#include "planner/arm_ik.hpp"
#include "test_skeleton.hpp"

namespace kiosk::planner {
namespace {

struct Arm {
  Skeleton skeleton = testing::small_human();
  ArmChain chain;
  std::vector<Eigen::Quaternionf> local;
  Eigen::Vector3f chest_position{0.6f, 1.35f, 0.35f};  // standing 35 cm in front of the wall

  Arm() : local(static_cast<std::size_t>(skeleton.joint_count()), Eigen::Quaternionf::Identity()) {
    chain = find_arm_chain(skeleton, *skeleton.find("RightIndex_end")).value();
  }

  ArmIkJob job(const Eigen::Vector3f& target, float weight = 1) {
    ArmIkJob j;
    j.skeleton = &skeleton;
    j.chain = &chain;
    j.chain_parent_position_m = chest_position;
    j.target_m = target;
    j.weight = weight;
    j.local_rotations = local;
    return j;
  }

  std::vector<Eigen::Vector3f> positions() {
    std::vector<Eigen::Vector3f> p(static_cast<std::size_t>(chain.count + 1));
    std::vector<Eigen::Quaternionf> r(p.size());
    arm_chain_positions(skeleton, chain, chest_position, Eigen::Quaternionf::Identity(), local, p, r);
    return p;
  }

  float elbow_flexion_deg() {
    auto p = positions();
    int e = chain.shoulder_index + 1;
    Eigen::Vector3f u = p[e] - p[e - 1], f = p[e + 1] - p[e];
    return std::atan2(u.cross(f).norm(), u.dot(f)) * 180.0f / 3.14159265f;
  }
};

TEST(ArmChain, StartsAtTheClavicleAndSkipsTheThumb) {
  Skeleton s = testing::small_human();
  auto chain = find_arm_chain(s, *s.find("RightIndex_end"));
  ASSERT_TRUE(chain) << chain.error().message;
  ASSERT_EQ(chain->count, 5);
  EXPECT_EQ(s.names[chain->joints[0]], "RightClavicle");
  EXPECT_EQ(chain->roles[0], ArmRole::kClavicle);
  EXPECT_EQ(chain->roles[1], ArmRole::kShoulder);
  EXPECT_EQ(chain->roles[2], ArmRole::kElbow);
  EXPECT_EQ(chain->roles[3], ArmRole::kWrist);
  EXPECT_EQ(chain->roles[4], ArmRole::kFinger);
  EXPECT_NEAR(chain->full_reach_m, 0.32f + 0.25f + 0.1f + 0.07f, 1e-5f);
}

TEST(ArmChain, RefusesAJointThatIsNotAnEndSite) {
  Skeleton s = testing::small_human();
  EXPECT_FALSE(find_arm_chain(s, *s.find("RightWrist")));
}

TEST(ArmIk, ReachesATargetOnTheBoardWithinReach) {
  Arm arm;
  Eigen::Vector3f target(0.35f, 1.3f, 0.0f);
  auto job = arm.job(target);
  ASSERT_TRUE(job.run());
  EXPECT_TRUE(job.reached) << "error " << job.error_m;
  EXPECT_LT((job.fingertip_m - target).norm(), 0.002f);
  EXPECT_GE(job.fingertip_m.z(), 0.0f);
  EXPECT_GT(arm.elbow_flexion_deg(), 2.0f);
}

TEST(ArmIk, StopsAtTheElbowLimitForAnUnreachableTarget) {
  Arm arm;
  auto job = arm.job({-0.8f, 1.3f, 0.0f});
  ASSERT_TRUE(job.run());
  EXPECT_FALSE(job.reached);
  EXPECT_GE(arm.elbow_flexion_deg(), 1.9f);
  for (const auto& q : arm.local) EXPECT_NEAR(q.norm(), 1.0f, 1e-4f);
}

TEST(ArmIk, WeightZeroKeepsTheCapturedFingertip) {
  Arm arm;
  Eigen::Vector3f before = arm.positions().back();
  auto job = arm.job({0.35f, 1.3f, 0.0f}, 0.0f);
  ASSERT_TRUE(job.run());
  EXPECT_LT((job.fingertip_m - before).norm(), 1e-4f);
}

TEST(ArmIk, HalfWeightGoesHalfWay) {
  Arm arm;
  Eigen::Vector3f before = arm.positions().back();
  Eigen::Vector3f target(0.35f, 1.3f, 0.05f);
  auto job = arm.job(target, 0.5f);
  ASSERT_TRUE(job.run());
  EXPECT_LT((job.fingertip_m - (before + 0.5f * (target - before))).norm(), 0.003f);
}

TEST(ArmIk, NeverPushesTheFingertipThroughTheWall) {
  Arm arm;
  auto job = arm.job({0.35f, 1.3f, -0.2f});
  job.wall_min_z_m = 0.004f;
  ASSERT_TRUE(job.run());
  EXPECT_GE(job.fingertip_m.z(), 0.004f - 0.0005f);
}

TEST(ArmIk, RefusesNonFiniteTargetsAndLeavesThePose) {
  Arm arm;
  auto job = arm.job({NAN, 1.3f, 0});
  EXPECT_FALSE(job.run());
  for (const auto& q : arm.local) EXPECT_TRUE(q.isApprox(Eigen::Quaternionf::Identity()));
}

}  // namespace
}  // namespace kiosk::planner
