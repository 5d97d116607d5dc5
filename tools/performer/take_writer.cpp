// Take files: BVH (via the project's writer), visitor CSV, Anvil annotation.
#include "performer/take_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "capture/annotation.hpp"
#include "capture/bvh.hpp"
#include "core/file_io.hpp"
#include "performer/pose.hpp"

namespace kiosk::performer {

Clip render_clip(const Body& body, const Skeleton& skeleton, const TakePlan& plan, double fps,
                 const dataset::BoardPose& board) {
  Clip clip;
  clip.skeleton = skeleton;
  clip.fps = fps;
  const int n = static_cast<int>(std::floor(plan.duration_s * fps + 1e-9));
  const int joints = skeleton.joint_count();
  clip.root_positions.reserve(n);
  clip.local_rotations.reserve(static_cast<std::size_t>(n) * joints);
  const Eigen::Matrix3d world_to_capture = board.capture_to_world_rotation().transpose();
  const Quat wc(world_to_capture);
  PoseSolver solver(body, skeleton);
  WorldPose pose;
  for (int f = 0; f < n; ++f) {
    solver.solve(plan, f / fps, pose);
    clip.root_positions.push_back(board.world_to_capture(pose.root_position).cast<float>());
    clip.local_rotations.push_back((wc * pose.local[0]).normalized().cast<float>());
    for (int j = 1; j < joints; ++j) clip.local_rotations.push_back(pose.local[j].cast<float>());
  }
  return clip;
}

namespace {

std::string visitor_csv(const TakePlan& plan, int frames, double fps, const dataset::BoardPose& board,
                        double units_per_metre) {
  std::ostringstream os;
  os << "time_s,x,y,z,facing_x,facing_y,facing_z\n";
  const Eigen::Matrix3d w2c = board.capture_to_world_rotation().transpose();
  char line[256];
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    const Vec3 v = plan.visitor_root.at(t);
    // The visitor faces the guide (standing by the map).
    Vec3 to_guide = plan.pelvis_xz.at(t) - v;
    to_guide.y() = 0;
    const Vec3 facing = w2c * (to_guide.norm() > 1e-6 ? to_guide.normalized() : Vec3(0, 0, -1));
    const Vec3 p = board.world_to_capture(v) * units_per_metre;
    std::snprintf(line, sizeof line, "%.4f,%.3f,%.3f,%.3f,%.5f,%.5f,%.5f\n", t, p.x(), p.y(), p.z(), facing.x(),
                  facing.y(), facing.z());
    os << line;
  }
  return os.str();
}

capture::Annotation annotation_of(const TakePlan& plan) {
  capture::Annotation a;
  capture::AnnotationTrack states{"states", {}}, contact{"contact", {}};
  for (const Span& s : plan.states) states.elements.push_back({s.start_s, s.end_s, s.label});
  for (const Span& s : plan.contacts) contact.elements.push_back({s.start_s, s.end_s, s.label});
  a.tracks.push_back(std::move(states));
  a.tracks.push_back(std::move(contact));
  return a;
}

}  // namespace

Status write_take(const std::string& dir, const TakeFiles& files, const Clip& clip, const TakePlan& plan, double fps,
                  const dataset::BoardPose& board, double units_per_metre) {
  namespace fs = std::filesystem;
  capture::BvhWriteOptions bvh;
  bvh.units_per_metre = units_per_metre;
  bvh.rotation_order = "ZXY";
  bvh.decimals = 5;
  if (Status s = capture::write_bvh((fs::path(dir) / files.guide_bvh).string(), clip, bvh); !s) return s;
  if (Status s = write_file_atomic((fs::path(dir) / files.visitor_csv).string(),
                                   visitor_csv(plan, clip.frame_count(), fps, board, units_per_metre));
      !s)
    return s;
  return capture::write_anvil((fs::path(dir) / files.annotation_anvil).string(), annotation_of(plan));
}

}  // namespace kiosk::performer
