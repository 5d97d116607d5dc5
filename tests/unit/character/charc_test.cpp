// tools/charc: glTF / VRM 1.0 / VRM 0.x import into the character blob, the real CC0 character,
// and damaged or incomplete files refused with errors naming the file and the bone or mesh.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "character/humanoid.hpp"
#include "character_fixture.hpp"

namespace kiosk {
namespace {

using character::HumanBone;
using guidechar::GlbFlavour;
using namespace kiosk::test;

int role_joint(const charc::CharacterSource& s, HumanBone b) {
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    if (s.joints[j].role == static_cast<int>(b)) return static_cast<int>(j);
  return -1;
}

class EveryFlavour : public ::testing::TestWithParam<GlbFlavour> {};

TEST_P(EveryFlavour, GuideCompilesWithItsHumanoidMapMorphsAndEyes) {
  auto s = import_file(guide_glb(GetParam()));
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->joints.size(), 28u);
  EXPECT_GT(s->indices.size() / 3, 5000u);
  EXPECT_NEAR(s->standing_height_m, 1.69f, 0.03f);
  for (HumanBone b : {HumanBone::kHips, HumanBone::kHead, HumanBone::kRightIndexDistal, HumanBone::kLeftToes,
                      HumanBone::kLeftShoulder, HumanBone::kLeftUpperArm, HumanBone::kUpperChest})
    EXPECT_GE(role_joint(*s, b), 0) << character::vrm_name(b);
  ASSERT_GE(s->fingertip_joint, 0);
  EXPECT_EQ(s->joints[static_cast<std::size_t>(s->fingertip_joint)].name, "rightIndexTip");
  EXPECT_GE(s->left_eye_joint, 0);
  EXPECT_GE(s->right_eye_joint, 0);
  ASSERT_EQ(s->morphs.size(), 2u);
  EXPECT_EQ(s->morphs[0].role, character::MorphRole::kAa);
  EXPECT_EQ(s->morphs[1].role, character::MorphRole::kBlink);
  ASSERT_EQ(s->textures.size(), 1u);
  EXPECT_EQ(s->textures[0].width, 64);
  // Every flavour lands facing +z with its left hand at +x (VRM 0.x is turned round).
  const auto& lh = s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kLeftHand))];
  EXPECT_GT(lh.bind_position_model.x(), 0.5f);
  const auto& toes = s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kLeftToes))];
  const auto& foot = s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kLeftFoot))];
  EXPECT_GT(toes.bind_position_model.z(), foot.bind_position_model.z());
  // The mouth opens downwards.
  float lowest = 0;
  for (const auto& d : s->morphs[0].deltas) lowest = std::min(lowest, d.delta_position_m[1]);
  EXPECT_LT(lowest, -0.02f);
  // T-pose arm: its rest difference turns the horizontal bone down onto the canonical rest.
  const auto& ua = s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kRightUpperArm))];
  const Eigen::Vector3f along = ua.to_canonical * Eigen::Vector3f(-1, 0, 0);
  EXPECT_NEAR(along.y(), -1.0f, 1e-4f);

  const auto bytes = blob_of(*s);
  auto view = character::CharacterView::open(bytes, "guide.blob");
  ASSERT_TRUE(view) << view.error().message;
  EXPECT_EQ(view->header().joint_count, 28u);
  EXPECT_EQ(view->header().mouth_morph, 0);
  EXPECT_EQ(view->header().blink_morph, 1);
  EXPECT_TRUE(view->skeleton().is_end_site[static_cast<std::size_t>(view->header().fingertip_joint)]);
}

INSTANTIATE_TEST_SUITE_P(Charc, EveryFlavour,
                         ::testing::Values(GlbFlavour::kVrm1, GlbFlavour::kVrm0, GlbFlavour::kPlain));

TEST(Charc, RealCc0CharacterCompilesAndSaysWhichImagesAreMissing) {
  if (!std::filesystem::exists(quaternius_path())) GTEST_SKIP() << "no " << quaternius_path();
  auto s = import_file(quaternius_path());
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->joints.size(), 65u);
  EXPECT_EQ(s->joints[static_cast<std::size_t>(s->fingertip_joint)].name, "index_04_leaf_r");
  EXPECT_EQ(s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kHips))].name, "pelvis");
  EXPECT_EQ(s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kRightUpperArm))].name, "upperarm_r");
  EXPECT_EQ(s->joints[static_cast<std::size_t>(role_joint(*s, HumanBone::kLeftShoulder))].name, "clavicle_l");
  EXPECT_NEAR(s->standing_height_m, 1.82f, 0.05f);
  EXPECT_EQ(s->textures.size(), 1u);  // the body's base colour; hair and eye images are not shipped
  bool named_missing = false;
  for (const auto& w : s->warnings) named_missing = named_missing || w.find("T_Hair_1_BaseColor") != std::string::npos;
  EXPECT_TRUE(named_missing);
  for (const auto& v : s->vertices) ASSERT_EQ(v.weights[0] + v.weights[1] + v.weights[2] + v.weights[3], 255);
  const auto bytes = blob_of(*s);
  auto view = character::CharacterView::open(bytes, "q.blob");
  ASSERT_TRUE(view) << view.error().message;
}

TEST(Charc, TruncatedGlbIsRefusedNamingTheFile) {
  const std::string good = guide_glb(GlbFlavour::kVrm1);
  auto bytes = read_file_bytes(good);
  ASSERT_TRUE(bytes);
  for (std::size_t keep : {std::size_t{0}, std::size_t{11}, std::size_t{200}, bytes->size() / 2}) {
    std::string warnings;
    auto m = charc::load_glb(std::span(*bytes).first(keep), "cut.glb", warnings);
    ASSERT_FALSE(m) << keep;
    EXPECT_NE(m.error().message.find("cut.glb"), std::string::npos) << m.error().message;
  }
}

tinygltf::Model loaded(const std::string& path) {
  std::string warnings;
  auto m = charc::load_gltf_file(path, warnings);
  EXPECT_TRUE(m);
  return *m;
}

std::string import_error(const tinygltf::Model& m, const charc::ImportOptions& options = {}) {
  auto s = charc::import_character(m, "bad.glb", options);
  return s ? std::string("(imported)") : s.error().message;
}

TEST(Charc, DamagedFilesGetErrorsNamingTheBoneOrMesh) {
  const auto base = loaded(guide_glb(GlbFlavour::kPlain));
  {
    auto m = base;
    m.skins.clear();
    EXPECT_NE(import_error(m).find("bad.glb: no skin"), std::string::npos) << import_error(m);
  }
  {
    auto m = base;
    m.skins[0].joints[3] = 999;
    EXPECT_NE(import_error(m).find("joint node 999"), std::string::npos) << import_error(m);
  }
  {
    auto m = base;  // a plain glTF whose arm joints the names do not give away
    m.nodes[static_cast<std::size_t>(14)].name = "bone_a";
    EXPECT_NE(import_error(m).find("humanoid bone(s)"), std::string::npos) << import_error(m);
  }
  {
    auto m = base;
    m.accessors[static_cast<std::size_t>(m.meshes[0].primitives[0].attributes["POSITION"])].count += 100000;
    EXPECT_NE(import_error(m).find("mesh 'guide' primitive 0 POSITION"), std::string::npos) << import_error(m);
  }
  {
    auto m = base;
    m.meshes[0].primitives[0].indices = 12345;
    EXPECT_NE(import_error(m).find("mesh 'guide' primitive 0 indices: accessor 12345"), std::string::npos)
        << import_error(m);
  }
  {
    auto m = base;
    m.nodes[3].scale = {-1, 1, 1};
    EXPECT_NE(import_error(m).find("joint 'upperChest': mirrored"), std::string::npos) << import_error(m);
  }
}

TEST(Charc, BoneMapFileMapsAPlainGltfAndRefusesUnknownBones) {
  auto m = loaded(guide_glb(GlbFlavour::kPlain));
  for (auto& n : m.nodes)
    if (n.name == "leftUpperArm") n.name = "Arm.L.001";
  const auto dir = scratch_dir();
  {
    std::ofstream(dir / "map.toml") << "[bones]\nhips = \"hips\"\nhead = \"head\"\nleftUpperArm = \"Arm.L.001\"\n";
    charc::ImportOptions o;
    o.bone_map_path = (dir / "map.toml").string();
    auto s = charc::import_character(m, "plain.glb", o);
    // Only the mapped bones have roles: the rest of the required ones are missing and named.
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("leftLowerArm"), std::string::npos) << s.error().message;
    EXPECT_EQ(s.error().message.find("leftUpperArm,"), std::string::npos) << s.error().message;
  }
  {
    std::ofstream(dir / "bad.toml") << "[bones]\nleftWing = \"hips\"\n";
    charc::ImportOptions o;
    o.bone_map_path = (dir / "bad.toml").string();
    auto s = charc::import_character(m, "plain.glb", o);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("bones.leftWing: not a humanoid bone"), std::string::npos) << s.error().message;
  }
  {
    std::ofstream(dir / "missing.toml") << "[bones]\nhips = \"Pelvis\"\n";
    charc::ImportOptions o;
    o.bone_map_path = (dir / "missing.toml").string();
    auto s = charc::import_character(m, "plain.glb", o);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("no node named 'Pelvis'"), std::string::npos) << s.error().message;
  }
}

// A vertex with 8 influences keeps its 4 largest, renormalised to 255.
TEST(Charc, MoreThanFourWeightsKeepTheLargestRenormalised) {
  auto m = loaded(guide_glb(GlbFlavour::kVrm1));
  auto& prim = m.meshes[0].primitives[0];
  const auto& wa = m.accessors[static_cast<std::size_t>(prim.attributes["WEIGHTS_0"])];
  const std::size_t count = wa.count;
  auto& buf = m.buffers[0].data;
  auto append = [&](const void* p, std::size_t bytes, int ctype) {
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    buf.insert(buf.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + bytes);
    m.bufferViews.push_back(v);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
    a.componentType = ctype;
    a.type = TINYGLTF_TYPE_VEC4;
    a.count = count;
    m.accessors.push_back(a);
    return static_cast<int>(m.accessors.size()) - 1;
  };
  std::vector<std::uint16_t> j1(count * 4);
  std::vector<float> w1(count * 4);
  for (std::size_t v = 0; v < count; ++v)
    for (std::size_t k = 0; k < 4; ++k) j1[v * 4 + k] = static_cast<std::uint16_t>(10 + k), w1[v * 4 + k] = 0.05f;
  prim.attributes["JOINTS_1"] = append(j1.data(), j1.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  prim.attributes["WEIGHTS_1"] = append(w1.data(), w1.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  auto s = charc::import_character(m, "eight.glb", {});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_GT(s->influences_dropped, 0u);
  for (const auto& v : s->vertices) {
    ASSERT_EQ(v.weights[0] + v.weights[1] + v.weights[2] + v.weights[3], 255);
    ASSERT_GE(v.weights[0], v.weights[1]);
  }
}

}  // namespace
}  // namespace kiosk
