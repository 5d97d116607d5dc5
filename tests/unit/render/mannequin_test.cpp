#include "render/mannequin_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "human_figure.hpp"
#include "render/body_parts.hpp"

namespace kiosk::render {
namespace {

using testing::make_test_human;

TEST(Mannequin, IsBuiltFromTheTestHumanWithinATriangleBudget) {
  auto mesh = build_mannequin(make_test_human());
  ASSERT_TRUE(mesh) << mesh.error().message;
  EXPECT_GT(mesh->triangle_count(), 1000);
  EXPECT_LT(mesh->triangle_count(), 12000);            // llvmpipe draws it twice per frame
  EXPECT_NEAR(mesh->standing_height_m, 1.70f, 0.04f);  // toe joint to crown
}

TEST(Mannequin, EveryPieceIsClosed) {
  auto mesh = build_mannequin(make_test_human());
  ASSERT_TRUE(mesh);
  // Each directed edge appears once and its reverse once, except at the capsule poles where
  // rings collapse to a point (zero-length edges).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  const auto& idx = mesh->indices;
  for (std::size_t t = 0; t < idx.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++edges[{idx[t + e], idx[t + (e + 1) % 3]}];
  int open = 0;
  for (const auto& [edge, count] : edges) {
    const auto& a = mesh->vertices[edge.first].position_model;
    const auto& b = mesh->vertices[edge.second].position_model;
    const bool degenerate = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    if (!degenerate && edges.count({edge.second, edge.first}) == 0) ++open;
  }
  EXPECT_EQ(open, 0);
}

TEST(Mannequin, FingertipGeometryEndsAtTheFingertipEndSite) {
  const Skeleton s = make_test_human();
  auto mesh = build_mannequin(s);
  ASSERT_TRUE(mesh);
  const int tip = *s.find("RightHandIndex3_end"), owner = *s.find("RightHandIndex3");
  const Eigen::Vector3f tip_pos = mesh->rest_positions_model[tip];
  float farthest = 1e9f;
  for (const auto& v : mesh->vertices)
    if (v.joints[0] == owner)
      farthest = std::min(farthest, Eigen::Vector3f(v.position_model[0], v.position_model[1], v.position_model[2]).x());
  EXPECT_NEAR(farthest, tip_pos.x(), 1e-3f);  // the right arm points along -x in the T-pose
}

TEST(Mannequin, EveryVertexIsWeightedToARealJoint) {
  const Skeleton s = make_test_human();
  auto mesh = build_mannequin(s);
  ASSERT_TRUE(mesh);
  for (const auto& v : mesh->vertices) {
    ASSERT_LT(v.joints[0], s.joint_count());
    ASSERT_EQ(v.weights[0] + v.weights[1] + v.weights[2] + v.weights[3], 255);
  }
}

TEST(Mannequin, AHandWithoutFingerJointsStillGetsAPointingFinger) {
  // Bandai-Namco style: Hand -> End Site, no finger joints.
  Skeleton s;
  s.names = {"joint_Root", "Hips",       "Spine",  "Chest",      "Neck",       "Head",       "Head_end", "Shoulder_R",
             "UpperArm_R", "LowerArm_R", "Hand_R", "Hand_R_end", "UpperLeg_R", "LowerLeg_R", "Foot_R",   "Foot_R_end"};
  s.parents = {-1, 0, 1, 2, 3, 4, 5, 3, 7, 8, 9, 10, 1, 12, 13, 14};
  s.rest_offsets = {{0, 0, 0},           {0, 0.93f, 0},  {0, 0.1f, 0},   {0, 0.15f, 0},
                    {0, 0.25f, 0},       {0, 0.09f, 0},  {0, 0.18f, 0},  {-0.02f, 0.19f, 0},
                    {-0.16f, 0, 0},      {-0.31f, 0, 0}, {-0.25f, 0, 0}, {-0.17f, 0, 0},
                    {-0.08f, -0.03f, 0}, {0, -0.42f, 0}, {0, -0.42f, 0}, {0, -0.04f, 0.15f}};
  s.is_end_site = {false, false, false, false, false, false, true,  false,
                   false, false, false, true,  false, false, false, true};
  auto mesh = build_mannequin(s);
  ASSERT_TRUE(mesh) << mesh.error().message;
  const int hand = *s.find("Hand_R");
  const float tip_x = mesh->rest_positions_model[*s.find("Hand_R_end")].x();
  float farthest = 0;
  for (const auto& v : mesh->vertices)
    if (v.joints[0] == hand) farthest = std::min(farthest, v.position_model[0]);
  EXPECT_NEAR(farthest, tip_x, 1e-3f);
  // The placement root (joint_Root -> Hips) is not drawn as a bone.
  for (const auto& v : mesh->vertices) EXPECT_NE(v.joints[0], 0);
}

TEST(Mannequin, RefusesMoreJointsThanTheSkinningBufferHolds) {
  Skeleton s;
  for (int i = 0; i < 130; ++i) {
    s.names.push_back("j" + std::to_string(i));
    s.parents.push_back(i - 1);
    s.rest_offsets.emplace_back(0, 0.01f, 0);
    s.is_end_site.push_back(false);
  }
  auto mesh = build_mannequin(s);
  ASSERT_FALSE(mesh);
  EXPECT_NE(mesh.error().message.find("130 joints"), std::string::npos);
}

TEST(BodyParts, NamesFromSeveralConventionsAreRecognised) {
  const Skeleton s = make_test_human();
  EXPECT_EQ(classify_bone(s, *s.find("RightArm"), *s.find("RightForeArm")), BodyPart::kUpperArm);
  EXPECT_EQ(classify_bone(s, *s.find("RightForeArm"), *s.find("RightHand")), BodyPart::kForearm);
  EXPECT_EQ(classify_bone(s, *s.find("RightShoulder"), *s.find("RightArm")), BodyPart::kClavicle);
  EXPECT_EQ(classify_bone(s, *s.find("Hips"), *s.find("LeftUpLeg")), BodyPart::kPelvis);
  EXPECT_EQ(classify_bone(s, *s.find("RightHandIndex1"), *s.find("RightHandIndex2")), BodyPart::kFinger);
}

}  // namespace
}  // namespace kiosk::render

namespace kiosk::render {
namespace {

TEST(Mannequin, BuiltInATurnedBindPoseTheEyesFaceWhereTheFeetPoint) {
  const Skeleton s = testing::make_test_human();
  // Bind pose: the rest pose turned 90 degrees about +y, so the figure faces +x.
  std::vector<Eigen::Quaternionf> locals(s.joint_count(), Eigen::Quaternionf::Identity());
  locals[0] = Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Eigen::Vector3f::UnitY()));
  std::vector<Eigen::Vector3f> p(s.joint_count());
  std::vector<Eigen::Quaternionf> r(s.joint_count());
  local_to_model(s, PoseView{Eigen::Vector3f::Zero(), locals}, p, r);
  const BindPose bind{p, r};
  auto mesh = build_mannequin(s, MannequinOptions{}, &bind);
  ASSERT_TRUE(mesh) << mesh.error().message;
  const int head = *s.find("Head");
  int eye_vertices = 0;
  for (const auto& v : mesh->vertices) {
    if (v.joints[0] != head || v.colour[0] > 100) continue;  // the dark eye vertices
    ++eye_vertices;
    EXPECT_GT(v.position_model[0], p[head].x() + 0.05f);
  }
  EXPECT_GT(eye_vertices, 0);
}

TEST(Mannequin, RefusesABindPoseOfTheWrongSize) {
  const Skeleton s = testing::make_test_human();
  std::vector<Eigen::Vector3f> p(3);
  std::vector<Eigen::Quaternionf> r(3);
  const BindPose bind{p, r};
  auto mesh = build_mannequin(s, MannequinOptions{}, &bind);
  ASSERT_FALSE(mesh);
  EXPECT_NE(mesh.error().message.find("bind pose has 3 joints"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::render
