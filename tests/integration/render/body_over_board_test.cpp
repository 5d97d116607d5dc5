// The body over the board (issue 22): the guide stands in front of the map with its torso over a
// route leg and its right hand (the pointing arm) on the board beside it. Pixels at the torso,
// the hand and the leg are compared between the modes and a frame without the guide.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "demo_scene.hpp"
#include "human_figure.hpp"
#include "render_harness.hpp"

namespace kiosk::render::testing {
namespace {

constexpr int kW = 480, kH = 270;

struct Rgb {
  int r = 0, g = 0, b = 0;
};

Rgb pixel(const Image& img, const Eigen::Vector2d& px) {
  const int x = std::clamp(static_cast<int>(px.x()), 0, img.width - 1);
  const int y = std::clamp(static_cast<int>(px.y()), 0, img.height - 1);
  if (img.rgba.empty()) return {};
  const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
  return {p[0], p[1], p[2]};
}

int delta(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// The guide at x 0.8 m in front of the board, turned as the demo's, pointing with the right hand
// at the board's left part; the leg runs from the hand to the board's right edge under the torso.
class BodyOverBoardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Skeleton s = make_test_human();
    guide_ = pointing_at(s, 0.8f, -0.5f, Eigen::Vector2f(0.2f, 1.45f));
    pose_ = guide_.pose.view();
    auto at = [&](const char* a, const char* b) {
      return Eigen::Vector2f(0.5f * (guide_.pose.positions[*s.find(a)] + guide_.pose.positions[*s.find(b)]).head<2>());
    };
    torso_ = at("Spine", "Spine1");
    hand_ = at("RightHand", "RightHandIndex1");
    elbow_ = *s.find("RightForeArm");
    leg_ = {Eigen::Vector3f(hand_.x(), hand_.y(), 0), Eigen::Vector3f(torso_.x(), torso_.y(), 0),
            Eigen::Vector3f(1.15f, torso_.y(), 0)};
  }

  // One frame with `style` (the pointing elbow filled in, unless `no_elbow`) over the demo
  // poster. One renderer at a time: the offscreen displays share one EGL display.
  Image shot(BodyOverBoardStyle style, bool with_guide, bool with_leg, bool no_elbow = false) {
    RendererConfig config;
    if (!no_elbow) style.pointing_elbow = elbow_;
    config.body_over_board = style;
    Harness h;
    const std::string error = h.open(kW, kH, config);
    EXPECT_TRUE(error.empty()) << error;
    if (!error.empty()) return Image{};
    const auto poster = make_demo_poster(480, 360);
    EXPECT_TRUE(h.renderer->set_poster(poster, 480, 360));
    homography_ = h.renderer->homography();
    RenderFrame frame;
    frame.show_poster = true;
    if (with_guide) frame.character = &pose_;
    if (with_leg) frame.overlays.current_leg = RouteLeg{leg_, 1.0f};
    auto image = h.render(frame);
    EXPECT_TRUE(image) << image.error().message;
    return image ? *image : Image{};
  }

  // Where a wall point lands in a shot (the default stage, 1920 px wide, scaled to the shot).
  Eigen::Vector2d px(const Eigen::Vector2f& wall) {
    if (homography_.wall_to_px.isIdentity()) (void)shot({}, false, false);
    return homography_.to_px(wall.cast<double>()) * (static_cast<double>(kW) / 1920.0);
  }

  Homography homography_;
  PointingPose guide_;
  CharacterPose pose_;
  Eigen::Vector2f torso_, hand_;
  int elbow_ = -1;
  std::vector<Eigen::Vector3f> leg_;
};

BodyOverBoardStyle style_of(BodyOverBoardMode mode, bool route_over_body) {
  BodyOverBoardStyle s;
  s.mode = mode;
  s.route_over_body = route_over_body;
  return s;
}

TEST_F(BodyOverBoardTest, TheSceneHasTheTorsoAndTheHandOnTheBoard) {
  for (const Eigen::Vector2f& p : {torso_, hand_}) {
    EXPECT_GT(p.x(), 0.05f);
    EXPECT_LT(p.x(), 1.15f);
    EXPECT_GT(p.y(), 0.95f);
    EXPECT_LT(p.y(), 1.75f);
  }
  EXPECT_GT((torso_ - hand_).norm(), 0.25f) << "the hand is not in front of the torso";
}

TEST_F(BodyOverBoardTest, SolidWithTheRoutePassLooksLikeTodayWithoutARoute) {
  const Image plain = shot({}, true, false);
  const Image split = shot(style_of(BodyOverBoardMode::kSolid, true), true, false);
  auto diff = compare_images(plain, split, 8);
  ASSERT_TRUE(diff) << diff.error().message;
  EXPECT_LE(diff->differing_pixels, 3) << "max delta " << diff->max_channel_delta;
}

TEST_F(BodyOverBoardTest, TheRouteIsDrawnOverTheTorsoOnlyWhenAsked) {
  // On the leg, a little right of the torso's centre line (still well inside the torso).
  const Eigen::Vector2d at = px(torso_ + Eigen::Vector2f(0.04f, 0));
  const Rgb under = pixel(shot({}, true, true), at);
  const Rgb above = pixel(shot(style_of(BodyOverBoardMode::kSolid, true), true, true), at);
  const Rgb leg_alone = pixel(shot({}, false, true), at);
  EXPECT_GT(delta(under, leg_alone), 60) << "without the option the torso hides the leg";
  EXPECT_LT(delta(above, leg_alone), 12) << "with it the leg's colour is there: " << above.r << "," << above.g << ","
                                         << above.b << " vs " << leg_alone.r << "," << leg_alone.g << ","
                                         << leg_alone.b;
}

TEST_F(BodyOverBoardTest, TheRouteIsNotDrawnOverThePointingHand) {
  const Eigen::Vector2d at = px(hand_);
  const Rgb plain = pixel(shot({}, true, true), at);
  const Rgb over = pixel(shot(style_of(BodyOverBoardMode::kSolid, true), true, true), at);
  const Rgb leg_alone = pixel(shot({}, false, true), at);
  ASSERT_GT(delta(plain, leg_alone), 40) << "the hand covers the leg's start";
  EXPECT_LT(delta(plain, over), 6);
}

TEST_F(BodyOverBoardTest, OutlineShowsTheBoardInsideTheTorsoAndDrawsItsSilhouette) {
  BodyOverBoardStyle outline = style_of(BodyOverBoardMode::kOutline, false);
  outline.outline_rgb = glm::vec3(1, 0, 1);                           // magenta: nowhere else in the frame
  const Eigen::Vector2d at = px(torso_ + Eigen::Vector2f(0, 0.06f));  // off the leg
  const Image solid = shot({}, true, false), ghost = shot(outline, true, false), board = shot({}, false, false);
  EXPECT_GT(delta(pixel(solid, at), pixel(board, at)), 40) << "the solid torso covers the board";
  EXPECT_LT(delta(pixel(ghost, at), pixel(board, at)), 6) << "the outline's inside is the board";
  auto magenta = [](const Image& img) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
      n += img.rgba[i] > 200 && img.rgba[i + 1] < 60 && img.rgba[i + 2] > 200;
    return n;
  };
  EXPECT_EQ(magenta(solid), 0);
  EXPECT_GT(magenta(ghost), 40) << "the silhouette's line over the board";
}

TEST_F(BodyOverBoardTest, LightBlendsTheTorsoOverTheBoard) {
  const BodyOverBoardStyle light = style_of(BodyOverBoardMode::kLight, false);
  const Eigen::Vector2d at = px(torso_ + Eigen::Vector2f(0, 0.06f));
  const Rgb solid = pixel(shot({}, true, false), at), board = pixel(shot({}, false, false), at);
  const Rgb seen = pixel(shot(light, true, false), at);
  const float a = light.light_alpha;
  auto mix = [&](int s, int b) { return static_cast<int>(a * s + (1 - a) * b); };
  const Rgb expected{mix(solid.r, board.r), mix(solid.g, board.g), mix(solid.b, board.b)};
  EXPECT_LT(delta(seen, expected), 10) << seen.r << "," << seen.g << "," << seen.b << " vs " << expected.r << ","
                                       << expected.g << "," << expected.b;
}

TEST_F(BodyOverBoardTest, ThePointingArmStaysSolidInEveryMode) {
  const Eigen::Vector2d at = px(hand_);
  const Rgb solid = pixel(shot({}, true, false), at), board = pixel(shot({}, false, false), at);
  ASSERT_GT(delta(solid, board), 40) << "the hand is seen against the board";
  EXPECT_LT(delta(pixel(shot(style_of(BodyOverBoardMode::kLight, true), true, false), at), solid), 6);
  EXPECT_LT(delta(pixel(shot(style_of(BodyOverBoardMode::kOutline, true), true, false), at), solid), 6);
}

TEST_F(BodyOverBoardTest, WithoutAnElbowTheHandIsSeeThroughToo) {
  const Eigen::Vector2d at = px(hand_);
  const Image ghost = shot(style_of(BodyOverBoardMode::kOutline, false), true, false, true);
  EXPECT_LT(delta(pixel(ghost, at), pixel(shot({}, false, false), at)), 6);
}

TEST(BodyOverBoardConfig, RefusesAnElbowOutsideTheSkeletonABadAlphaAndANegativeWidth) {
  Harness h;
  RendererConfig config;
  config.body_over_board.mode = BodyOverBoardMode::kLight;
  config.body_over_board.pointing_elbow = 500;
  EXPECT_NE(h.open(kW, kH, config).find("pointing elbow 500"), std::string::npos);
  config.body_over_board.pointing_elbow = -1;
  config.body_over_board.light_alpha = 1.5f;
  Harness again;
  EXPECT_NE(again.open(kW, kH, config).find("light_alpha"), std::string::npos);
  config.body_over_board.light_alpha = 0.5f;
  config.body_over_board.outline_width_m = -0.01f;
  Harness third;
  EXPECT_NE(third.open(kW, kH, config).find("outline_width_m"), std::string::npos);
}

TEST(BodyOverBoardConfig, NamesRoundTripAndUnknownOnesAreRefused) {
  for (auto m : {BodyOverBoardMode::kSolid, BodyOverBoardMode::kLight, BodyOverBoardMode::kOutline}) {
    auto back = body_over_board_mode(body_over_board_name(m));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, m);
  }
  auto bad = body_over_board_mode("ghost");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("\"ghost\""), std::string::npos);
}

TEST(BodyOverBoardConfig, TheSolidJointsAreTheElbowAndBelowAndTheirTrianglesAreSplitOff) {
  const Skeleton s = make_test_human();
  const std::vector<bool> solid = solid_joints(s, *s.find("RightForeArm"));
  auto is = [&](const char* name) { return static_cast<bool>(solid[static_cast<std::size_t>(*s.find(name))]); };
  EXPECT_TRUE(is("RightForeArm"));
  EXPECT_TRUE(is("RightHand"));
  EXPECT_TRUE(is("RightHandIndex3_end"));
  EXPECT_FALSE(is("RightArm"));
  EXPECT_FALSE(is("LeftForeArm"));
  EXPECT_FALSE(is("Spine1"));
  const std::vector<bool> none = solid_joints(s, -1);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);

  auto mesh = build_mannequin(s);
  ASSERT_TRUE(mesh) << mesh.error().message;
  const SplitIndices split = split_body_triangles(*mesh, solid);
  EXPECT_EQ(split.solid.size() + split.rest.size(), std::size_t{mesh->mouth.first_index});
  ASSERT_FALSE(split.solid.empty());
  for (std::uint32_t v : split.solid) EXPECT_TRUE(solid[mesh->vertices[v].joints[0]]) << "vertex " << v;
  for (std::uint32_t v : split.rest) EXPECT_FALSE(solid[mesh->vertices[v].joints[0]]) << "vertex " << v;
  EXPECT_TRUE(split_body_triangles(*mesh, none).solid.empty());
}

}  // namespace
}  // namespace kiosk::render::testing
