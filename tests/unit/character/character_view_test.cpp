// runtime/character: CharacterView::open accepts an intact blob and refuses damaged ones with
// errors naming the blob, the section and the joint / submesh / morph; humanoid roles by name.
#include <gtest/gtest.h>

#include <limits>

#include "character/humanoid.hpp"
#include "character_fixture.hpp"

namespace kiosk {
namespace {

using namespace kiosk::test;
using character::HumanBone;

charc::CharacterSource guide() {
  auto s = import_file(guide_glb(guidechar::GlbFlavour::kVrm1));
  EXPECT_TRUE(s);
  return *s;
}

std::string open_error(const charc::CharacterSource& s) {
  const auto bytes = blob_of(s);
  auto v = character::CharacterView::open(bytes, "c.blob");
  return v ? std::string("(opened)") : v.error().message;
}

TEST(CharacterView, FlippedByteFailsTheSectionHash) {
  auto bytes = blob_of(guide());
  bytes[bytes.size() / 2] ^= std::byte{0x40};
  auto v = character::CharacterView::open(bytes, "c.blob");
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("c.blob"), std::string::npos) << v.error().message;
}

TEST(CharacterView, SemanticDamageIsNamed) {
  {
    auto s = guide();
    s.joints[5].parent = 7;
    EXPECT_NE(open_error(s).find("section CJNT: joint 5 'head': parent 7"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.joints[6].role = s.joints[5].role;
    EXPECT_NE(open_error(s).find("humanoid bone head given twice"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.vertices[10].weights[0] -= 1;
    EXPECT_NE(open_error(s).find("vertex 10: weights sum to 254"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.vertices[3].joints[0] = 200;
    EXPECT_NE(open_error(s).find("vertex 3: joint 200 out of range"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.indices[7] = 1u << 30;
    EXPECT_NE(open_error(s).find("section CIDX: index 7"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.submeshes[0].texture = 4;
    EXPECT_NE(open_error(s).find("submesh 0 'guide/0': texture 4"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    std::swap(s.morphs[0].deltas[0], s.morphs[0].deltas[1]);
    EXPECT_NE(open_error(s).find("morph 0 'aa'"), std::string::npos) << open_error(s);
  }
  {
    auto s = guide();
    s.joints[2].bind_position_model.x() = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(open_error(s).find("joint 2 'chest': non-finite position"), std::string::npos) << open_error(s);
  }
}

TEST(CharacterView, WrongKindIsRefused) {
  blob::BlobWriter w(blob::fourcc("MAP "));
  auto bytes = w.finish();
  ASSERT_TRUE(bytes);
  EXPECT_FALSE(character::CharacterView::open(*bytes, "map.blob"));
}

Skeleton named(std::vector<std::string> names) {
  Skeleton s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    s.names.push_back(names[i]);
    s.parents.push_back(static_cast<int>(i) - 1);
    s.rest_offsets.emplace_back(0, 0, 0);
    s.is_end_site.push_back(names[i].find("_end") != std::string::npos);
  }
  return s;
}

int role_of(const Skeleton& s, const std::vector<int>& roles, const char* name) {
  return roles[static_cast<std::size_t>(*s.find(name))];
}

TEST(Humanoid, CaptureNamesOfEveryConventionGetTheirRoles) {
  const auto ours = named({"Hips", "Spine", "Chest", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow",
                           "LeftWrist", "RightIndex1", "RightIndex2", "RightIndex3", "RightIndex3_end", "LeftHip",
                           "LeftKnee", "LeftAnkle", "LeftToe"});
  auto r = character::roles_from_names(ours);
  EXPECT_EQ(role_of(ours, r, "LeftCollar"), static_cast<int>(HumanBone::kLeftShoulder));
  EXPECT_EQ(role_of(ours, r, "LeftShoulder"), static_cast<int>(HumanBone::kLeftUpperArm));
  EXPECT_EQ(role_of(ours, r, "LeftHip"), static_cast<int>(HumanBone::kLeftUpperLeg));
  EXPECT_EQ(role_of(ours, r, "RightIndex3"), static_cast<int>(HumanBone::kRightIndexDistal));
  EXPECT_EQ(role_of(ours, r, "RightIndex3_end"), -1);
  const auto cmu = named({"Hips", "LowerBack", "Spine", "Spine1", "Neck", "Neck1", "Head", "LeftShoulder", "LeftArm",
                          "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"});
  r = character::roles_from_names(cmu);
  EXPECT_EQ(role_of(cmu, r, "LeftShoulder"), static_cast<int>(HumanBone::kLeftShoulder));
  EXPECT_EQ(role_of(cmu, r, "LeftArm"), static_cast<int>(HumanBone::kLeftUpperArm));
  EXPECT_EQ(role_of(cmu, r, "LeftLeg"), static_cast<int>(HumanBone::kLeftLowerLeg));
  EXPECT_EQ(role_of(cmu, r, "Spine1"), static_cast<int>(HumanBone::kUpperChest));
  EXPECT_EQ(role_of(cmu, r, "Neck1"), -1);
  const auto bandai = named({"joint_Root", "Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L",
                             "LowerArm_L", "Hand_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"});
  r = character::roles_from_names(bandai);
  EXPECT_EQ(role_of(bandai, r, "joint_Root"), -1);
  EXPECT_EQ(role_of(bandai, r, "Shoulder_L"), static_cast<int>(HumanBone::kLeftShoulder));
  EXPECT_EQ(role_of(bandai, r, "UpperArm_L"), static_cast<int>(HumanBone::kLeftUpperArm));
  EXPECT_EQ(role_of(bandai, r, "Toes_R"), static_cast<int>(HumanBone::kRightToes));
  const auto mixamo = named({"mixamorig:Hips", "mixamorig:RightHandIndex1", "mixamorig:RightHandIndex4"});
  r = character::roles_from_names(mixamo);
  EXPECT_EQ(r[0], static_cast<int>(HumanBone::kHips));
  EXPECT_EQ(r[1], static_cast<int>(HumanBone::kRightIndexProximal));
  EXPECT_EQ(r[2], -1);
}

TEST(Humanoid, VrmNamesRoundTripAndVrm0ThumbsShift) {
  for (int b = 0; b < character::kHumanBoneCount; ++b)
    EXPECT_EQ(character::from_vrm_name(character::vrm_name(static_cast<HumanBone>(b))), static_cast<HumanBone>(b));
  EXPECT_EQ(character::from_vrm_name("leftThumbProximal", true), HumanBone::kLeftThumbMetacarpal);
  EXPECT_EQ(character::from_vrm_name("leftThumbIntermediate", true), HumanBone::kLeftThumbProximal);
  EXPECT_FALSE(character::from_vrm_name("leftWing"));
}

}  // namespace
}  // namespace kiosk
