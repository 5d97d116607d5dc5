// The pose solver: its joint positions agree with forward kinematics of the rotations it
// returns, the fingertip lands on its target, feet stay where the plan puts them, joints bend
// the human way.
#include <gtest/gtest.h>

#include "performer/body.hpp"
#include "performer/pose.hpp"
#include "performer/script.hpp"
#include "performer/stepping.hpp"

namespace kiosk::performer {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI; }

struct Fixture : ::testing::Test {
  Body body = make_body(1.70);
  Skeleton skeleton = make_skeleton(body);
  BoardGeometry board;
  TakePlan plan = plan_take(body, board, {"t", 0, 27.0, 42});
};

TEST_F(Fixture, SkeletonIsValidWithTheFingertipEndSite) {
  ASSERT_TRUE(skeleton.validate().ok()) << skeleton.validate().error().message;
  ASSERT_EQ(skeleton.joint_count(), kJointCount);
  EXPECT_TRUE(skeleton.is_end_site[kRightIndexTip]);
  EXPECT_EQ(skeleton.names[kRightIndexTip], "RightIndex3_end");
  EXPECT_NEAR(body.full_reach_m(), 0.748, 0.001);  // human-motion.md: about 0.72 m at 1.70 m
}

TEST_F(Fixture, PositionsMatchForwardKinematicsOfTheLocalRotations) {
  PoseSolver solver(body, skeleton);
  WorldPose pose;
  std::vector<Eigen::Vector3f> pos(kJointCount);
  std::vector<Eigen::Quaternionf> rot(kJointCount), local(kJointCount);
  for (double t = 0; t < plan.duration_s; t += 0.77) {
    solver.solve(plan, t, pose);
    for (int j = 0; j < kJointCount; ++j) local[j] = pose.local[j].cast<float>();
    local_to_model(skeleton, PoseView{pose.root_position.cast<float>(), local}, pos, rot);
    for (int j = 0; j < kJointCount; ++j)
      ASSERT_LT((pos[j].cast<double>() - pose.positions[j]).norm(), 1e-4) << "joint " << j << " t " << t;
  }
}

TEST_F(Fixture, ElbowAndWristBendTheHumanWay) {
  PoseSolver solver(body, skeleton);
  WorldPose pose;
  for (int seed = 1; seed < 40; ++seed) {
    const TakePlan plan = plan_take(body, board, {"t", seed, 27.0, std::uint64_t(seed) * 7919});
    for (double t = 0; t < plan.duration_s; t += 0.1) {
      solver.solve(plan, t, pose);
      const auto& p = pose.positions;
      const double elbow = angle_deg(p[kRightElbow] - p[kRightShoulder], p[kRightWrist] - p[kRightElbow]);
      const double wrist = angle_deg(p[kRightWrist] - p[kRightElbow], p[kRightIndex1] - p[kRightWrist]);
      std::string state;
      for (const Span& sp : plan.states)
        if (t >= sp.start_s && t < sp.end_s) state = sp.label;
      ASSERT_LT(elbow, 140.5) << "seed " << seed << " t " << t << " " << state << " blend " << plan.arm_blend.at(t)
                              << " point " << plan.pointing.at(t);
      ASSERT_LT(wrist, 69) << "seed " << seed << " t " << t << " " << state << " blend " << plan.arm_blend.at(t)
                           << " point " << plan.pointing.at(t);
    }
  }
}

TEST_F(Fixture, FingertipIsOnTheBoardThroughEveryContact) {
  PoseSolver solver(body, skeleton);
  WorldPose pose;
  ASSERT_FALSE(plan.contacts.empty());
  for (const Span& c : plan.contacts)
    for (double t = c.start_s; t < c.end_s; t += 0.05) {
      solver.solve(plan, t, pose);
      const double z = pose.positions[kRightIndexTip].z();
      ASSERT_GE(z, 0.0) << "t " << t;
      ASSERT_LT(z, 0.02) << "t " << t;
    }
}

TEST_F(Fixture, PlantedFeetDoNotMove) {
  PoseSolver solver(body, skeleton);
  WorldPose pose;
  for (double t = 0; t < plan.duration_s; t += 0.05) {
    solver.solve(plan, t, pose);
    for (bool left : {true, false}) {
      const FootState f = foot_at(left ? plan.left_foot : plan.right_foot, t);
      if (!f.planted) continue;
      ASSERT_LT((pose.positions[left ? kLeftAnkle : kRightAnkle] - f.ankle).norm(), 1e-6) << t;
    }
  }
}

}  // namespace
}  // namespace kiosk::performer

#include "performer/session.hpp"

namespace kiosk::performer {
namespace {

TEST(DefaultSession, EveryFrameKeepsTheWristAndElbowInRange) {
  SessionOptions o;
  const SessionScript script = script_session(o);
  const Skeleton skeleton = make_skeleton(script.body);
  PoseSolver solver(script.body, skeleton);
  WorldPose pose;
  for (const TakeRequest& r : script.takes) {
    const TakePlan plan = plan_take(script.body, BoardGeometry{}, r);
    for (int f = 0; f < plan.duration_s * 30; ++f) {
      const double t = f / 30.0;
      solver.solve(plan, t, pose);
      const auto& p = pose.positions;
      const double wrist = angle_deg(p[kRightWrist] - p[kRightElbow], p[kRightIndex1] - p[kRightWrist]);
      ASSERT_LT(wrist, 70) << r.name << " f " << f << " blend " << plan.arm_blend.at(t) << " point "
                           << plan.pointing.at(t) << " lift " << plan.lift_m.at(t);
    }
  }
}

}  // namespace
}  // namespace kiosk::performer
