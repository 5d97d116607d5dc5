// Golden images of fixed scenes at 480x270 (the default 1920x1080 stage, scaled).
#include <gtest/gtest.h>

#include "demo_scene.hpp"
#include "render_harness.hpp"

namespace kiosk::render::testing {
namespace {

class Golden : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string error = h.open(480, 270);
    ASSERT_TRUE(error.empty()) << error;
  }
  Harness h;
};

TEST_F(Golden, GuidePointingAlongTheLegWithAllOverlays) {
  DemoScene scene;
  make_demo_scene(h.skeleton, 0.7f, scene);
  auto image = h.render(scene.frame);
  ASSERT_TRUE(image) << image.error().message;
  expect_matches_golden("guide_pointing_480x270", *image);
}

TEST_F(Golden, PreviewOverThePoster) {
  const auto poster = make_demo_poster(480, 360);
  ASSERT_TRUE(h.renderer->set_poster(poster, 480, 360));
  DemoScene scene;
  make_demo_scene(h.skeleton, 0.4f, scene);
  scene.frame.show_poster = true;
  scene.frame.overlays.list = {};
  auto image = h.render(scene.frame);
  ASSERT_TRUE(image) << image.error().message;
  expect_matches_golden("preview_poster_480x270", *image);
}

TEST_F(Golden, CalibrationTestPatternOnAKeystonedProjector) {
  ProjectorCalibration c;
  c.width_px = 1920;
  c.height_px = 1080;
  c.board_corners_px = {Eigen::Vector2d(640, 620), Eigen::Vector2d(1240, 660), Eigen::Vector2d(1220, 190),
                        Eigen::Vector2d(680, 150)};
  ASSERT_TRUE(h.renderer->set_calibration(c));
  RenderFrame frame;
  frame.test_pattern = true;
  auto image = h.render(frame);
  ASSERT_TRUE(image) << image.error().message;
  expect_matches_golden("test_pattern_480x270", *image);
}

}  // namespace
}  // namespace kiosk::render::testing
