// A compiled character drawn by the renderer on the offscreen display (llvmpipe here): the
// default guide instead of the mannequin in the demo scene (golden image within tolerance), its
// fingertip where the capture's points, the mouth and the blink morphs visible, the real CC0
// character drawn with its texture, and a character that cannot follow refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "character_fixture.hpp"
#include "demo_scene.hpp"
#include "human_figure.hpp"
#include "render/skinned_character_renderer.hpp"
#include "render_harness.hpp"

namespace kiosk::render::testing {
namespace {

struct Compiled {
  std::vector<std::byte> bytes;
  character::CharacterView view;
};

Compiled compile(const std::string& glb) {
  auto source = kiosk::test::import_file(glb);
  EXPECT_TRUE(source) << source.error().message;
  Compiled c{kiosk::test::blob_of(*source), {}};
  auto view = character::CharacterView::open(c.bytes, glb);
  EXPECT_TRUE(view) << view.error().message;
  c.view = std::move(*view);
  return c;
}

int differing(const Image& a, const Image& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (std::size_t k = 0; k < 3; ++k)
      if (std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k])) > 24) {
        ++n;
        break;
      }
  return n;
}

class CharacterGl : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string err = h_.open(480, 270);
    if (!err.empty()) GTEST_SKIP() << "no offscreen GL: " << err;
    make_demo_scene(h_.skeleton, 0.8f, scene_);
  }
  int fingertip() const { return *h_.skeleton.find("RightHandIndex3_end"); }
  Harness h_;
  DemoScene scene_;
};

TEST_F(CharacterGl, DefaultGuideReplacesTheMannequinAndPointsWhereTheCapturePoints) {
  auto mannequin = h_.render(scene_.frame);
  ASSERT_TRUE(mannequin);
  const Compiled guide = compile(kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
  ASSERT_TRUE(h_.renderer->use_character(guide.view, h_.skeleton, fingertip()));
  auto img = h_.render(scene_.frame);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_GT(differing(*mannequin, *img), 300) << "the character is not the mannequin";
  const auto& last = h_.renderer->character_stage()->last();
  EXPECT_LT(last.fingertip_error_m, 0.003f);
  EXPECT_LT((last.fingertip_target_world - scene_.guide.fingertip_world).norm(), 1e-5f);
  // Something of the figure is lit around where it stands.
  EXPECT_GT(count_lit(*img, 0, 0, 480, 270, 60), 2000);
  expect_matches_golden("character_guide_480", *img);
}

TEST_F(CharacterGl, MouthOpensThroughTheAaPreset) {
  const Compiled guide = compile(kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
  ASSERT_TRUE(h_.renderer->use_character(guide.view, h_.skeleton, fingertip()));
  scene_.pose_view.mouth_open = 0;
  auto closed = h_.render(scene_.frame);
  scene_.pose_view.mouth_open = 1;
  auto open = h_.render(scene_.frame);
  ASSERT_TRUE(closed && open);
  EXPECT_GT(differing(*closed, *open), 0);
}

// The blink morph closes the eyes: drawn directly, facing the room, at a close framing.
TEST(CharacterBlink, EyesCloseWithTheBlinkMorph) {
  Harness h;
  const std::string err = h.open(480, 480);
  if (!err.empty()) GTEST_SKIP() << "no offscreen GL: " << err;
  const Compiled guide = compile(kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
  SkinnedCharacterRenderer r;
  ASSERT_TRUE(r.init(guide.view));
  std::vector<Eigen::Vector3f> p;
  std::vector<Eigen::Quaternionf> q;
  for (const auto& j : guide.view.joints()) {
    p.emplace_back(j.bind_position_model_m[0], j.bind_position_model_m[1], j.bind_position_model_m[2] + 0.5f);
    q.emplace_back(j.bind_rotation_model[3], j.bind_rotation_model[0], j.bind_rotation_model[1],
                   j.bind_rotation_model[2]);
  }
  // The head fills the frame: x in [-0.15, 0.15], y in [1.45, 1.75].
  glm::mat4 clip(1.0f);
  clip[0][0] = 1 / 0.15f, clip[1][1] = 1 / 0.15f, clip[2][2] = -0.5f, clip[3][1] = -1.60f / 0.15f;
  auto draw = [&](float blink) -> Image {
    EXPECT_TRUE(h.display->begin_frame());
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    EXPECT_TRUE(r.draw({p, q, 0, blink}, clip, false, CharacterStyle{}));
    EXPECT_TRUE(h.display->present());
    Image img;
    img.width = img.height = 480;
    img.rgba.resize(480 * 480 * 4);
    EXPECT_TRUE(h.display->read_pixels(img.rgba));
    return img;
  };
  const Image open = draw(0), shut = draw(1);
  EXPECT_GT(differing(open, shut), 200) << "the eyes close";
}

TEST_F(CharacterGl, RealCc0CharacterIsDrawnWithItsTexture) {
  if (!std::filesystem::exists(kiosk::test::quaternius_path())) GTEST_SKIP() << "no " << kiosk::test::quaternius_path();
  const Compiled q = compile(kiosk::test::quaternius_path());
  ASSERT_TRUE(h_.renderer->use_character(q.view, h_.skeleton, fingertip()));
  auto img = h_.render(scene_.frame);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_GT(count_lit(*img, 0, 0, 480, 270, 60), 2000);
  EXPECT_LT(h_.renderer->character_stage()->last().fingertip_error_m, 0.005f);
}

TEST_F(CharacterGl, ACharacterThatCannotFollowIsRefusedAndTheMannequinStays) {
  const Compiled guide = compile(kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
  Skeleton armless = h_.skeleton;
  for (auto& n : armless.names)
    if (n.find("RightArm") != std::string::npos) n = "Wing";
  const Status s = h_.renderer->use_character(guide.view, armless, fingertip());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("rightUpperArm"), std::string::npos) << s.error().message;
  EXPECT_EQ(h_.renderer->character_stage(), nullptr);
}

// The light / outline body is cut from the mannequin's mesh: a compiled character is refused
// with the reason while the board asks for it, and the mannequin stays.
TEST(CharacterBodyOverBoard, ACharacterIsRefusedWhileTheBoardAsksForTheLightBody) {
  RendererConfig config;
  config.body_over_board.mode = BodyOverBoardMode::kLight;
  Harness h;
  const std::string err = h.open(480, 270, config);
  if (!err.empty()) GTEST_SKIP() << "no offscreen GL: " << err;
  const Compiled guide = compile(kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
  const Status s = h.renderer->use_character(guide.view, h.skeleton, *h.skeleton.find("RightHandIndex3_end"));
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("mannequin only"), std::string::npos) << s.error().message;
  EXPECT_EQ(h.renderer->character_stage(), nullptr);
}

}  // namespace
}  // namespace kiosk::render::testing
