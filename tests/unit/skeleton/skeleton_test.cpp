// Skeleton: find(), validate() rejections, and FK against poses computed by hand.
#include "skeleton/skeleton.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace kiosk {
namespace {

using Eigen::AngleAxisf;
using Eigen::Quaternionf;
using Eigen::Vector3f;

constexpr float kHalfPi = std::numbers::pi_v<float> / 2;

// root -> a -> b (end site), each bone 1 m along +x of its parent.
Skeleton chain3() {
  Skeleton s;
  s.names = {"root", "a", "b"};
  s.parents = {-1, 0, 1};
  s.rest_offsets = {Vector3f(0, 0, 0), Vector3f(1, 0, 0), Vector3f(1, 0, 0)};
  s.is_end_site = {false, false, true};
  return s;
}

Quaternionf rot_z(float angle) { return Quaternionf(AngleAxisf(angle, Vector3f::UnitZ())); }
Quaternionf rot_x(float angle) { return Quaternionf(AngleAxisf(angle, Vector3f::UnitX())); }

void expect_near(const Vector3f& actual, const Vector3f& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0f, 1e-6f)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

TEST(Skeleton, FindReturnsIndexOrNothing) {
  const Skeleton s = chain3();
  EXPECT_EQ(s.find("a"), 1);
  EXPECT_EQ(s.find("missing"), std::nullopt);
}

TEST(Skeleton, ValidChainPasses) { EXPECT_TRUE(chain3().validate().ok()); }

TEST(Skeleton, ValidateRejectsEmpty) {
  const Status st = Skeleton{}.validate();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("no joints"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsSizeMismatch) {
  Skeleton s = chain3();
  s.rest_offsets.pop_back();
  const Status st = s.validate();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("sizes disagree"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsRootWithParent) {
  Skeleton s = chain3();
  s.parents[0] = 0;
  ASSERT_FALSE(s.validate().ok());
  EXPECT_NE(s.validate().error().message.find("root"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsParentAfterChild) {
  Skeleton s = chain3();
  s.parents[1] = 2;
  ASSERT_FALSE(s.validate().ok());
  EXPECT_NE(s.validate().error().message.find("does not precede"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsSelfParent) {
  Skeleton s = chain3();
  s.parents[2] = 2;
  EXPECT_FALSE(s.validate().ok());
}

TEST(Skeleton, ValidateRejectsDuplicateName) {
  Skeleton s = chain3();
  s.names[2] = "a";
  ASSERT_FALSE(s.validate().ok());
  EXPECT_NE(s.validate().error().message.find("duplicate"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsEmptyName) {
  Skeleton s = chain3();
  s.names[1].clear();
  ASSERT_FALSE(s.validate().ok());
  EXPECT_NE(s.validate().error().message.find("empty name"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsChildOfEndSite) {
  Skeleton s = chain3();
  s.is_end_site[1] = true;
  ASSERT_FALSE(s.validate().ok());
  EXPECT_NE(s.validate().error().message.find("end site"), std::string::npos);
}

TEST(Skeleton, ValidateRejectsNonFiniteOffset) {
  Skeleton s = chain3();
  s.rest_offsets[1].x() = std::nanf("");
  EXPECT_FALSE(s.validate().ok());
}

TEST(LocalToModel, IdentityPoseStacksRestOffsets) {
  const Skeleton s = chain3();
  const std::vector<Quaternionf> rotations(3, Quaternionf::Identity());
  std::vector<Vector3f> positions(3);
  std::vector<Quaternionf> model(3);
  local_to_model(s, PoseView{Vector3f(0, 2, 0), rotations}, positions, model);
  expect_near(positions[0], Vector3f(0, 2, 0));
  expect_near(positions[1], Vector3f(1, 2, 0));
  expect_near(positions[2], Vector3f(2, 2, 0));
}

// Root +90° about z turns the chain from +x to +y; joint a another +90° about z turns the last
// bone to -x: root (0,0,0), a (0,1,0), b (-1,1,0).
TEST(LocalToModel, NinetyDegreeTurnsAboutZ) {
  const Skeleton s = chain3();
  const std::vector<Quaternionf> rotations = {rot_z(kHalfPi), rot_z(kHalfPi), Quaternionf::Identity()};
  std::vector<Vector3f> positions(3);
  std::vector<Quaternionf> model(3);
  local_to_model(s, PoseView{Vector3f::Zero(), rotations}, positions, model);
  expect_near(positions[0], Vector3f(0, 0, 0));
  expect_near(positions[1], Vector3f(0, 1, 0));
  expect_near(positions[2], Vector3f(-1, 1, 0));
  EXPECT_TRUE(model[2].isApprox(rot_z(2 * kHalfPi), 1e-6f) ||
              model[2].coeffs().isApprox(-rot_z(2 * kHalfPi).coeffs(), 1e-6f));
}

// Mixed axes: root +90° about z (x -> y), a +90° about x in its own frame. a's frame is the
// root's, rotated, so a's local x-axis bone (to b) is along world +y still, but b's frame is
// rotated; check via an extra child offset along local y.
TEST(LocalToModel, NinetyDegreeTurnsAboutDifferentAxes) {
  Skeleton s = chain3();
  s.rest_offsets[2] = Vector3f(0, 1, 0);  // b sits 1 m along a's local y
  const std::vector<Quaternionf> rotations = {rot_z(kHalfPi), rot_x(kHalfPi), Quaternionf::Identity()};
  std::vector<Vector3f> positions(3);
  std::vector<Quaternionf> model(3);
  local_to_model(s, PoseView{Vector3f(1, 0, 0), rotations}, positions, model);
  // a = root + Rz(90)(1,0,0) = (1,1,0). b = a + Rz(90) Rx(90) (0,1,0) = a + Rz(90)(0,0,1)
  // = a + (0,0,1) = (1,1,1).
  expect_near(positions[1], Vector3f(1, 1, 0));
  expect_near(positions[2], Vector3f(1, 1, 1));
}

}  // namespace
}  // namespace kiosk
