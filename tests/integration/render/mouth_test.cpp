// The guide's mouth: a dark slot on the face below the eyes that moves with the head and opens
// with CharacterPose::mouth_open (runtime/voice drives it): the mesh has it last, on the head
// joint, in front of the face; its transform scales its height about the upper lip; and
// rendered facing the room, an open mouth darkens more of the face than a closed one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/mat4x4.hpp>
#include <cstdio>

#include "human_figure.hpp"
#include "render_harness.hpp"

namespace kiosk::render::testing {
namespace {

TEST(Mouth, IsTheLastPieceOfTheMeshOnTheHeadInFrontOfTheFace) {
  const Skeleton s = make_test_human();
  auto mesh = build_mannequin(s);
  ASSERT_TRUE(mesh) << mesh.error().message;
  const MannequinMouth& m = mesh->mouth;
  ASSERT_EQ(m.joint, *s.find("Head"));
  EXPECT_GT(m.index_count, 0u);
  EXPECT_EQ(m.first_index + m.index_count, mesh->indices.size());
  // Between the chin and the eyes (skull base 0.896 H, crown 1.0 H), on the front (+z: the
  // test human faces the room).
  float floor_y = 1e9f;
  for (const auto& p : mesh->rest_positions_model) floor_y = std::min(floor_y, p.y());
  const float h = mesh->standing_height_m;
  const float head_z = mesh->rest_positions_model[m.joint].z();
  for (std::uint32_t i = m.first_index; i < mesh->indices.size(); ++i) {
    const MannequinVertex& v = mesh->vertices[mesh->indices[i]];
    ASSERT_EQ(v.joints[0], m.joint);
    const float height_frac = (v.position_model[1] - floor_y) / h;
    EXPECT_GT(height_frac, 0.90f);
    EXPECT_LT(height_frac, 0.95f);
    EXPECT_GT(v.position_model[2] - head_z, 0.07f);  // the face is ~9 cm in front of the head's axis
  }
}

TEST(Mouth, OpensByScalingItsHeightAboutTheUpperLip) {
  MannequinMouth m;
  m.upper_lip_model = Eigen::Vector3f(0, 1.6f, 0.09f);
  m.closed_fraction = 0.2f;
  const Eigen::Vector3f lip(0, 1.6f, 0.09f), chin(0, 1.57f, 0.09f), corner(0.02f, 1.585f, 0.09f);
  auto apply = [](const glm::mat4& t, const Eigen::Vector3f& p) {
    const glm::vec4 q = t * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
    return Eigen::Vector3f(q.x, q.y, q.z);
  };
  auto same = [](const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (std::abs(a[c][r] - b[c][r]) > 1e-6f) return false;
    return true;
  };
  EXPECT_TRUE(same(mouth_matrix(m, 1.0f), glm::mat4(1.0f)));
  const glm::mat4 closed = mouth_matrix(m, 0.0f);
  EXPECT_TRUE(apply(closed, lip).isApprox(lip));
  EXPECT_NEAR(apply(closed, chin).y(), 1.6f - 0.2f * 0.03f, 1e-6f);
  EXPECT_NEAR(apply(closed, corner).x(), 0.02f, 1e-6f);             // as wide as ever
  EXPECT_TRUE(same(mouth_matrix(m, 7.0f), mouth_matrix(m, 1.0f)));  // clamped
  EXPECT_TRUE(same(mouth_matrix(m, -1.0f), closed));
}

// Dark pixels (all channels below 90) in a box around the head.
int dark_pixels_around(const Image& img, const Eigen::Vector2d& centre_px, int half) {
  int n = 0;
  for (int y = int(centre_px.y()) - half; y < int(centre_px.y()) + half; ++y)
    for (int x = int(centre_px.x()) - half; x < int(centre_px.x()) + half; ++x) {
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      if (p[0] < 90 && p[1] < 90 && p[2] < 90) ++n;
    }
  return n;
}

TEST(Mouth, AnOpenMouthShowsOnTheFaceAndAClosedOneAsASlot) {
  RendererConfig config;
  config.character.outline_width_m = 0;  // only the eyes and the mouth are dark on the face
  Harness h;
  ASSERT_TRUE(h.open(1920, 1080, config).empty());
  const WorldPose pose = standing(h.skeleton, Eigen::Vector3f(1.5f, 0.95f, 0.6f));
  const int head = *h.skeleton.find("Head");
  const Eigen::Vector2d face_px =
      h.renderer->homography().to_px((pose.positions[head].head<2>() + Eigen::Vector2f(0, 0.05f)).cast<double>());
  auto dark_at = [&](float open) {
    CharacterPose view = pose.view();
    view.mouth_open = open;
    RenderFrame frame;
    frame.character = &view;
    auto image = h.render(frame);
    EXPECT_TRUE(image) << image.error().message;
    return image ? dark_pixels_around(*image, face_px, 40) : 0;
  };
  const int closed = dark_at(0.0f), half = dark_at(0.5f), open = dark_at(1.0f);
  std::printf("dark face pixels: closed %d, half %d, open %d\n", closed, half, open);
  EXPECT_GT(half, closed + 5);
  EXPECT_GT(open, half + 5);
}

}  // namespace
}  // namespace kiosk::render::testing
