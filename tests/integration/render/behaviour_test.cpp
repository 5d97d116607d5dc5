// What the renderer must get right beyond looking the same as yesterday: the fingertip lands
// on the pointed spot after the projector warp, Japanese renders as glyphs, a full-HD frame
// works on llvmpipe, and a degenerate calibration is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "demo_scene.hpp"
#include "human_figure.hpp"
#include "render_harness.hpp"

namespace kiosk::render::testing {
namespace {

ProjectorCalibration keystoned_stage() {
  ProjectorCalibration c = default_stage_calibration(BoardGeometry{}, 1920, 1080);
  const Eigen::Vector2d nudge[4] = {{30, -10}, {-40, 25}, {20, 40}, {-25, -30}};
  for (int i = 0; i < 4; ++i) c.board_corners_px[i] += nudge[i];
  return c;
}

// The lit pixel farthest along `dir` within `radius` of `near`, as a pixel centre.
Eigen::Vector2d extreme_lit_pixel(const Image& img, const Eigen::Vector2d& near, const Eigen::Vector2d& dir,
                                  int radius) {
  Eigen::Vector2d best = near;
  double best_t = -1e9;
  for (int y = int(near.y()) - radius; y <= int(near.y()) + radius; ++y)
    for (int x = int(near.x()) - radius; x <= int(near.x()) + radius; ++x) {
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      if (count_lit(img, x, y, x + 1, y + 1, 40) == 0) continue;
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      if (p.dot(dir) > best_t) best_t = p.dot(dir), best = p;
    }
  return best;
}

TEST(Fingertip, LandsOnThePointedSpotWithin2PxAfterAKeystoneWarp) {
  RendererConfig config;
  config.calibration = keystoned_stage();
  config.character.outline_width_m = 0;  // measure the body itself
  Harness h;
  const std::string error = h.open(1920, 1080, config);
  ASSERT_TRUE(error.empty()) << error;
  const Eigen::Vector2f spot(0.72f, 1.38f);
  const PointingPose guide = pointing_at(h.skeleton, 1.45f, -0.5f, spot);
  ASSERT_LT((guide.fingertip_world.head<2>() - spot).norm(), 1e-4f) << "the arm must reach";
  const CharacterPose view = guide.pose.view();
  RenderFrame frame;
  frame.character = &view;
  auto image = h.render(frame);
  ASSERT_TRUE(image) << image.error().message;

  const Homography& H = h.renderer->homography();
  const Eigen::Vector2d spot_px = H.to_px(spot.cast<double>());
  const int knuckle = *h.skeleton.find("RightHandIndex2");
  const Eigen::Vector2d dir = (spot_px - H.to_px(guide.pose.positions[knuckle].head<2>().cast<double>())).normalized();
  const Eigen::Vector2d tip_px = extreme_lit_pixel(*image, spot_px, dir, 30);
  EXPECT_LT((tip_px - spot_px).norm(), 2.0)
      << "fingertip pixel " << tip_px.transpose() << ", spot pixel " << spot_px.transpose();
}

TEST(Fingertip, TheGlowIsCentredOnTheSameSpot) {
  RendererConfig config;
  config.calibration = keystoned_stage();
  Harness h;
  const std::string error = h.open(1920, 1080, config);
  ASSERT_TRUE(error.empty()) << error;
  const Eigen::Vector3f spot(0.72f, 1.38f, 0);
  RenderFrame frame;
  frame.overlays.glow = GlowSpot{true, spot, 1.0f};
  auto image = h.render(frame);
  ASSERT_TRUE(image) << image.error().message;
  const Eigen::Vector2d spot_px = h.renderer->homography().to_px(spot.head<2>().cast<double>());
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < image->height; ++y)
    for (int x = 0; x < image->width; ++x) {
      const double w = image->rgba[(static_cast<std::size_t>(y) * image->width + x) * 4 + 0];
      sx += w * (x + 0.5), sy += w * (y + 0.5), sw += w;
    }
  ASSERT_GT(sw, 0);
  EXPECT_LT((Eigen::Vector2d(sx / sw, sy / sw) - spot_px).norm(), 2.0);
}

TEST(Text, JapaneseSubtitleShapesToRealGlyphs) {
  Harness h;
  ASSERT_TRUE(h.open(64, 64).empty());
  auto text = TextRenderer::open(kDefaultFontPath);
  ASSERT_TRUE(text) << text.error().message;
  const TextMetrics m = (*text)->prepare("この道を進むと図書館です。", 0.05f);
  EXPECT_EQ(m.glyph_count, 13);
  EXPECT_EQ(m.missing_glyphs, 0);
  EXPECT_EQ((*text)->prepare("\uE000\uE001", 0.05f).missing_glyphs, 2);  // private use: none
}

TEST(Text, JapaneseSubtitleRendersGlyphsNotBoxes) {
  RendererConfig config;
  config.layout.subtitle_em_m = 0.15f;  // about 40 px per em: strokes well resolved
  Harness h;
  ASSERT_TRUE(h.open(960, 540, config).empty());
  auto render_line = [&](const char* utf8) {
    RenderFrame frame;
    frame.overlays.subtitles = Subtitles{"", utf8};
    auto image = h.render(frame);
    EXPECT_TRUE(image) << image.error().message;
    return std::move(*image);
  };
  const Image glyphs = render_line("図書館");
  const Image boxes = render_line("\uE000\uE001\uE002");  // three .notdef boxes, same width
  int ink_glyphs = count_lit(glyphs, 0, 0, 960, 540, 160);
  int ink_boxes = count_lit(boxes, 0, 0, 960, 540, 160);
  std::printf("inked pixels: 図書館 %d, three .notdef boxes %d\n", ink_glyphs, ink_boxes);
  ASSERT_GT(ink_glyphs, 500) << "no ink: the subtitle did not render";
  ASSERT_GT(ink_boxes, 0);
  int differing = 0;
  for (std::size_t i = 0; i < glyphs.rgba.size(); i += 4)
    if ((glyphs.rgba[i] > 160) != (boxes.rgba[i] > 160)) ++differing;
  // A box glyph is an outline; 図書館 has many more strokes: more ink and a different shape.
  EXPECT_GT(ink_glyphs, ink_boxes * 1.3);
  EXPECT_GT(differing, ink_boxes / 2);
}

TEST(FullHd, ACompleteFrameRendersAt1920x1080OnThisMachine) {
  Harness h;
  const std::string error = h.open(1920, 1080);
  ASSERT_TRUE(error.empty()) << error;
  std::printf("display: %s\n", h.display->describe().c_str());
  DemoScene scene;
  make_demo_scene(h.skeleton, 0.6f, scene);
  auto image = h.render(scene.frame);
  ASSERT_TRUE(image) << image.error().message;
  const std::string out = std::string(KIOSK_BUILD_DIR) + "/render-out";
  std::filesystem::create_directories(out);
  if (write_png(out + "/full_hd.png", *image)) std::printf("wrote %s/full_hd.png\n", out.c_str());
  const Homography& H = h.renderer->homography();
  // The guide's chest and the list panel are lit; the floor below the board is dark.
  const Eigen::Vector2d chest =
      H.to_px(scene.guide.pose.positions[*h.skeleton.find("Spine1")].head<2>().cast<double>());
  EXPECT_GT(count_lit(*image, int(chest.x()) - 10, int(chest.y()) - 10, int(chest.x()) + 10, int(chest.y()) + 10, 60),
            300);
  const Eigen::Vector2d floor = H.to_px(Eigen::Vector2d(0.3, 0.15));
  EXPECT_EQ(count_lit(*image, int(floor.x()) - 20, int(floor.y()) - 20, int(floor.x()) + 20, int(floor.y()) + 20, 20),
            0);
}

TEST(Calibration, RendererRefusesDegenerateCornersWithAClearError) {
  RendererConfig config;
  config.calibration.board_corners_px = {Eigen::Vector2d(100, 500), Eigen::Vector2d(500, 500),
                                         Eigen::Vector2d(900, 500), Eigen::Vector2d(100, 100)};
  Harness h;
  const std::string error = h.open(64, 64, config);
  EXPECT_NE(error.find("lie on one line"), std::string::npos) << error;
}

TEST(Calibration, ARefusedUpdateKeepsThePreviousHomography) {
  Harness h;
  ASSERT_TRUE(h.open(64, 64).empty());
  const Eigen::Matrix3d before = h.renderer->homography().wall_to_px;
  ProjectorCalibration bad = h.renderer->calibration();
  std::swap(bad.board_corners_px[0], bad.board_corners_px[1]);
  Status s = h.renderer->set_calibration(bad);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("convex"), std::string::npos) << s.error().message;
  EXPECT_TRUE(h.renderer->homography().wall_to_px.isApprox(before));
}

}  // namespace
}  // namespace kiosk::render::testing
