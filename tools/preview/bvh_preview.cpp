#include "bvh_preview.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "clip_stage.hpp"
#include "frame_output.hpp"
#include "gl_stage.hpp"
#include "poster_image.hpp"

namespace kiosk::preview {
namespace {

int fail(const Error& e) { return std::fprintf(stderr, "preview: %s\n", e.message.c_str()), 1; }

}  // namespace

int run_bvh_preview(const Options& a) {
  if (Status s = prepare_output_folder(a.out); !s) return fail(s.error());
  auto staged = stage_bvh(a.bvh, a.stage);
  if (!staged) return fail(staged.error());
  const Clip& clip = staged->clip;
  std::fprintf(stderr, "%s: %d joints, %d frames at %.1f fps; scale %.5f (%s); fingertip %s\n", a.bvh.c_str(),
               clip.skeleton.joint_count(), clip.frame_count(), clip.fps, staged->scale_used,
               staged->scale_reason.c_str(),
               staged->fingertip >= 0 ? clip.skeleton.names[staged->fingertip].c_str() : "none");
  auto poster = poster_or_placeholder(a.poster, 4 * a.width);
  if (!poster) return fail(poster.error());
  const render::BindPose bind{staged->bind_positions, staged->bind_rotations};
  auto stage = GlStage::open(clip.skeleton, render::RendererConfig{}, &bind, *poster, a.width, a.height);
  if (!stage) return fail(stage.error());

  int total = (clip.frame_count() + a.every - 1) / a.every;
  if (a.max_frames > 0) total = std::min(total, a.max_frames);
  ContactSheet sheet(4, 320);
  const int sheet_every = std::max(1, total / 12);
  std::vector<Eigen::Vector3f> positions(clip.skeleton.joint_count()), trail;
  std::vector<Eigen::Quaternionf> rotations(clip.skeleton.joint_count());
  render::Image image;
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
    if (Status s = stage->draw(frame, image); !s) return fail(s.error());
    if (Status s = render::write_png(frame_path(a.out, i), image); !s) return fail(s.error());
    if (i % sheet_every == 0) sheet.add(image);
    progress(i + 1, total);
  }
  if (Status s = sheet.write(a.out + "/contact.png"); !s) return fail(s.error());
  auto mp4 = encode_mp4(a.out, clip.fps / a.every);
  if (!mp4) return fail(mp4.error());
  std::fprintf(stderr, "wrote %d frames and %s/contact.png; %s\n", total, a.out.c_str(), mp4->c_str());
  return 0;
}

}  // namespace kiosk::preview
