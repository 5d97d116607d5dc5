#include "demo_scene.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::render::testing {

void make_demo_scene(const Skeleton& skeleton, float reveal_fraction, DemoScene& s, float guide_root_x) {
  s.route = {{0.30f, 1.05f, 0}, {0.30f, 1.30f, 0}, {0.85f, 1.30f, 0}, {0.85f, 1.62f, 0}, {1.05f, 1.62f, 0}};
  s.leg = {s.route[1], s.route[2]};
  const Eigen::Vector2f target = polyline_point_at(s.leg, reveal_fraction);
  s.guide = pointing_at(skeleton, guide_root_x, -0.5f, target);
  s.pose_view = s.guide.pose.view();
  s.markers = {{MarkerKind::kYouAreHere, s.route.front(), "現在地 You are here"},
               {MarkerKind::kDestination, s.route.back(), "Library 図書館"}};
  s.destinations = {"Library  図書館", "Cafeteria  食堂", "Gymnasium  体育館", "Main gate  正門"};
  s.english = "Go along this path, then turn left to the library.";
  s.japanese = "この道を進んで、左に曲がると図書館です。";

  RenderFrame& f = s.frame;
  f.character = &s.pose_view;
  f.overlays.route_world = s.route;
  f.overlays.current_leg = RouteLeg{s.leg, reveal_fraction};
  f.overlays.glow = GlowSpot{true, s.guide.fingertip_world, 1.0f};
  f.overlays.markers = s.markers;
  f.overlays.list = DestinationList{s.destinations, 0, "Destinations  行き先"};
  f.overlays.subtitles = Subtitles{s.english, s.japanese};
}

std::vector<std::uint8_t> make_demo_poster(int w, int h) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  auto put = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 4];
    p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = static_cast<float>(x) / w, v = static_cast<float>(y) / h;  // v down
      const bool road = std::fmod(u * 6.0f + 0.05f, 1.0f) < 0.06f || std::fmod(v * 5.0f, 1.0f) < 0.07f;
      const bool park = u > 0.52f && u < 0.78f && v > 0.55f && v < 0.8f;
      const bool title = v < 0.07f;
      if (title) put(x, y, 40, 70, 110);
      else if (road) put(x, y, 250, 250, 245);
      else if (park) put(x, y, 170, 215, 160);
      else put(x, y, 225, 218, 200);
    }
  }
  return px;
}

}  // namespace kiosk::render::testing
