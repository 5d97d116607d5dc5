// A fixed scene for golden images, benchmarks and tools/preview's demo mode: the test human
// pointing along a route leg on the default board, with every overlay on (route, revealed leg,
// glow at the fingertip, markers with labels, destination list, EN + JA subtitles), and a
// procedural stand-in for the map poster (until tools/mapc's poster is wired in).
#pragma once

#include <string>
#include <vector>

#include "human_figure.hpp"
#include "render/overlays.hpp"
#include "render/renderer.hpp"

namespace kiosk::render::testing {

struct DemoScene {
  PointingPose guide;
  CharacterPose pose_view;
  std::vector<Eigen::Vector3f> route;
  std::vector<Eigen::Vector3f> leg;
  std::vector<Marker> markers;
  std::vector<std::string> destinations;
  std::string english, japanese;
  RenderFrame frame;  // points into the members above: do not copy a DemoScene
};

// reveal_fraction: how much of the current leg is drawn; the guide points at its end, standing
// with its hips at x = guide_root_x (1.45: right of the board; 0.8: in front of its right half).
void make_demo_scene(const Skeleton& skeleton, float reveal_fraction, DemoScene& out, float guide_root_x = 1.45f);

// A pale campus-like map image (roads, blocks, a title bar), RGBA8 top-down.
std::vector<std::uint8_t> make_demo_poster(int width_px, int height_px);

}  // namespace kiosk::render::testing
