// preview --bvh FILE [--poster PNG] [--at X,Z] [--yaw DEG] [--scale S] [--size WxH]
//         [--every N] [--max-frames N] --out DIR
//
// First step of the issue-7 preview: renders a capture clip (BVH, read through tools/capture)
// as the projected guide standing beside the wall map, over the map poster (tools/mapc's PNG
// with --poster, a plain placeholder board otherwise), to DIR/frame_NNNNN.png, DIR/contact.png
// (12 evenly spaced frames) and DIR/preview.mp4 when ffmpeg is installed. The pointing
// fingertip leaves a trail on the wall and glows while it is within 15 cm of the wall. What
// the full tool adds once the planner exists (issue 6): --motion/--map/--from/--to/--visitor/
// --variant, the route overlays fed from the plan, and the three variants side by side.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "clip_stage.hpp"
#include "frame_output.hpp"
#include "hal/display_offscreen.hpp"
#include "render/image_io/png_image.hpp"
#include "render/renderer.hpp"

namespace kiosk::preview {
namespace {

struct Args {
  std::string bvh, poster, out;
  StageOptions stage;
  int width = 960, height = 540, every = 1, max_frames = 0;
};

const char* kUsage =
    "usage: preview --bvh FILE [--poster PNG] [--at X,Z] [--yaw DEG] [--scale S]\n"
    "               [--size WxH] [--every N] [--max-frames N] --out DIR\n";

Result<Args> parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) return make_error("preview: " + k + " needs a value\n" + kUsage);
    const char* v = argv[++i];
    if (k == "--bvh") a.bvh = v;
    else if (k == "--poster") a.poster = v;
    else if (k == "--out") a.out = v;
    else if (k == "--at" && std::sscanf(v, "%f,%f", &a.stage.at_xz.x(), &a.stage.at_xz.y()) == 2) {}
    else if (k == "--yaw") a.stage.yaw_deg = std::strtof(v, nullptr);
    else if (k == "--scale") a.stage.scale = std::strtod(v, nullptr);
    else if (k == "--size" && std::sscanf(v, "%dx%d", &a.width, &a.height) == 2) {}
    else if (k == "--every") a.every = std::max(1, std::atoi(v));
    else if (k == "--max-frames") a.max_frames = std::atoi(v);
    else return make_error("preview: bad option " + k + " " + v + "\n" + kUsage);
  }
  if (a.bvh.empty() || a.out.empty()) return make_error(std::string("preview: --bvh and --out are required\n") + kUsage);
  return a;
}

// A pale board with a 10 cm grid, standing in for the poster when none is given.
render::Image placeholder_poster() {
  render::Image img{600, 450, std::vector<std::uint8_t>(600 * 450 * 4, 255)};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      const bool grid = x % 50 == 0 || y % 50 == 0;
      p[0] = grid ? 190 : 232, p[1] = grid ? 195 : 228, p[2] = grid ? 205 : 215;
    }
  return img;
}

int run(const Args& a) {
  auto staged = stage_bvh(a.bvh, a.stage);
  if (!staged) return std::fprintf(stderr, "%s\n", staged.error().message.c_str()), 1;
  const Clip& clip = staged->clip;
  std::fprintf(stderr, "%s: %d joints, %d frames at %.1f fps; scale %.5f (%s); fingertip %s\n",
               a.bvh.c_str(), clip.skeleton.joint_count(), clip.frame_count(), clip.fps,
               staged->scale_used, staged->scale_reason.c_str(),
               staged->fingertip >= 0 ? clip.skeleton.names[staged->fingertip].c_str() : "none");
  auto display = hal::open_offscreen_display({a.width, a.height, hal::EglPlatform::kSurfaceless});
  if (!display) return std::fprintf(stderr, "%s\n", display.error().message.c_str()), 1;
  if (Status s = (*display)->begin_frame(); !s) return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
  const render::BindPose bind{staged->bind_positions, staged->bind_rotations};
  auto renderer = render::Renderer::create(clip.skeleton, render::RendererConfig{}, &bind);
  if (!renderer) return std::fprintf(stderr, "%s\n", renderer.error().message.c_str()), 1;
  auto poster = a.poster.empty() ? Result<render::Image>(placeholder_poster()) : render::read_png(a.poster);
  if (!poster) return std::fprintf(stderr, "%s\n", poster.error().message.c_str()), 1;
  if (Status s = (*renderer)->set_poster(poster->rgba, poster->width, poster->height); !s)
    return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
  std::filesystem::create_directories(a.out);

  int total = (clip.frame_count() + a.every - 1) / a.every;
  if (a.max_frames > 0) total = std::min(total, a.max_frames);
  ContactSheet sheet(4, 320);
  const int sheet_every = std::max(1, total / 12);
  std::vector<Eigen::Vector3f> positions(clip.skeleton.joint_count()), trail;
  std::vector<Eigen::Quaternionf> rotations(clip.skeleton.joint_count());
  render::Image image{a.width, a.height, std::vector<std::uint8_t>(std::size_t(a.width) * a.height * 4)};
  const std::string name = std::filesystem::path(a.bvh).filename().string();
  for (int i = 0; i < total; ++i) {
    const int f = i * a.every;
    pose_in_world(*staged, a.stage, f, positions, rotations);
    render::RenderFrame frame;
    const render::CharacterPose pose{positions, rotations};
    frame.character = &pose;
    frame.show_poster = true;
    if (staged->fingertip >= 0) {
      const Eigen::Vector3f tip = positions[staged->fingertip];
      if (tip.z() < 0.25f) trail.emplace_back(tip.x(), tip.y(), 0.0f);
      frame.overlays.glow = {tip.z() < 0.15f, tip, 1.0f};
    }
    frame.overlays.current_leg = {trail, 1.0f};
    const std::string en = name + "  frame " + std::to_string(f + 1) + " / " + std::to_string(clip.frame_count());
    const std::string ja = "フレーム " + std::to_string(f + 1) + " / " + std::to_string(clip.frame_count());
    frame.overlays.subtitles = {en, ja};
    if (Status s = (*display)->begin_frame(); !s) return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
    const auto size = (*display)->size();
    if (Status s = (*renderer)->render(frame, {(*display)->framebuffer(), size.width_px, size.height_px}); !s)
      return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
    if (Status s = (*display)->present(); !s) return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
    if (Status s = (*display)->read_pixels(image.rgba); !s) return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
    if (Status s = render::write_png(frame_path(a.out, i), image); !s)
      return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
    if (i % sheet_every == 0) sheet.add(image);
    progress(i + 1, total);
  }
  if (Status s = sheet.write(a.out + "/contact.png"); !s) return std::fprintf(stderr, "%s\n", s.error().message.c_str()), 1;
  std::fprintf(stderr, "wrote %d frames and %s/contact.png; %s\n", total, a.out.c_str(),
               encode_mp4(a.out, clip.fps / a.every).c_str());
  return 0;
}

}  // namespace
}  // namespace kiosk::preview

int main(int argc, char** argv) {
  auto args = kiosk::preview::parse(argc, argv);
  if (!args) return std::fprintf(stderr, "%s", args.error().message.c_str()), 2;
  return kiosk::preview::run(*args);
}
