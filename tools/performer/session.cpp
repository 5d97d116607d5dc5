// Session generation: plan, render and write every take (in parallel), then dataset.toml.
#include "performer/session.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/file_io.hpp"
#include "performer/body.hpp"
#include "performer/script.hpp"
#include "performer/take_writer.hpp"

namespace kiosk::performer {
namespace {

constexpr double kUnitsPerMetre = 100;  // the BVH and CSV are written in centimetres

std::vector<double> explain_lengths_s(const SessionOptions& o, Rng& rng) {
  const double total = o.explain_frames_total * (o.takes / 15.0);
  std::vector<double> w(static_cast<std::size_t>(o.takes));
  double sum = 0;
  for (double& x : w) {
    x = std::clamp(1.0 + rng.normal(0, 0.12), 0.75, 1.25);
    sum += x;
  }
  std::vector<double> out;
  for (double x : w) out.push_back(std::round(total * x / sum) / o.fps);
  return out;
}

dataset::Dataset describe(const SessionOptions& o, const std::vector<TakeFiles>& files) {
  dataset::Dataset d;
  d.name = "performer-default";
  d.description = "Synthetic guide capture session (tools/performer), seed " + std::to_string(o.seed);
  d.fps = o.fps;
  d.units = "cm";
  d.metres_per_unit = 1.0 / kUnitsPerMetre;
  d.up_axis = dataset::UpAxis::kY;
  d.board = session_board_pose();
  d.fingertip = "RightIndex3_end";
  for (const auto& [role, joint] : joint_roles()) d.joints[role] = joint;
  d.states = {"idle", "greet", "listen", "explain", "point-space", "farewell"};
  d.explain_state = "explain";
  for (int i = 0; i < o.takes; ++i) {
    dataset::Take t;
    char name[32];
    std::snprintf(name, sizeof name, "take%02d", i + 1);
    t.name = name;
    t.guide = files[static_cast<std::size_t>(i)].guide_bvh;
    t.visitor = files[static_cast<std::size_t>(i)].visitor_csv;
    t.annotation = files[static_cast<std::size_t>(i)].annotation_anvil;
    d.takes.push_back(t);
  }
  return d;
}

}  // namespace

SessionScript script_session(const SessionOptions& o) {
  Rng session_rng(o.seed * 0x9E3779B97F4A7C15ull + 17);
  SessionScript script;
  script.body = make_body(1.70 + session_rng.uniform(-0.04, 0.04));
  const std::vector<double> explain_s = explain_lengths_s(o, session_rng);
  for (int i = 0; i < o.takes; ++i) {
    char base[32];
    std::snprintf(base, sizeof base, "take%02d", i + 1);
    script.takes.push_back({base, i, explain_s[static_cast<std::size_t>(i)], session_rng.bits()});
  }
  return script;
}

dataset::BoardPose session_board_pose() {
  // Capture frame: the mocap system's origin is in the middle of the room, its +x axis points
  // from the wall into the room and its z axis runs along the wall (to the left seen from the
  // room), y up. The board's lower-left corner is 2 m from the origin along −x and 1.5 m
  // along +z, 0.9 m above the floor.
  dataset::BoardPose b;
  b.origin_m = Vec3(-2.0, 0.9, 1.5);
  b.u_axis = Vec3(0, 0, -1);
  b.v_axis = Vec3(0, 1, 0);
  b.width_m = 1.2;
  b.height_m = 0.9;
  b.lower_edge_m = 0.9;
  return b;
}

namespace {

// Only a folder that holds a session (a dataset.toml), an empty one or none is replaced: --out
// pointed at a folder of other files must not wipe it.
Status check_replaceable(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return {};  // made, with its parents, by staging_folder
  if (!fs::is_directory(dir, ec)) return make_error(dir + ": exists and is not a folder");
  if (fs::exists(fs::path(dir) / "dataset.toml", ec) || fs::is_empty(dir, ec)) return {};
  return make_error(dir + ": exists and holds no dataset.toml: not replacing a folder that is not a capture session");
}

// The session's files into o.out_dir, which exists and is empty.
Result<SessionSummary> write_session_into(const SessionOptions& o) {
  const SessionScript script = script_session(o);
  const Body& body = script.body;
  const std::vector<TakeRequest>& requests = script.takes;
  const Skeleton skeleton = make_skeleton(body);
  const BoardGeometry board;
  const dataset::BoardPose pose = session_board_pose();
  std::vector<TakeFiles> files;
  for (const TakeRequest& r : requests)
    files.push_back({r.name + "_guide.bvh", r.name + "_visitor.csv", r.name + ".anvil"});

  SessionSummary summary;
  summary.takes = o.takes;
  std::mutex mu;
  std::string first_error;
  std::atomic<int> next{0};
  int done = 0;
  auto worker = [&] {
    for (int i = next++; i < o.takes; i = next++) {
      const TakePlan plan = plan_take(body, board, requests[static_cast<std::size_t>(i)]);
      const Clip clip = render_clip(body, skeleton, plan, o.fps, pose);
      Status s = write_take(o.out_dir, files[static_cast<std::size_t>(i)], clip, plan, o.fps, pose, kUnitsPerMetre);
      std::lock_guard<std::mutex> lock(mu);
      if (!s && first_error.empty()) first_error = s.error().message;
      summary.frames += clip.frame_count();
      summary.explain_frames_planned += std::lround(requests[static_cast<std::size_t>(i)].explain_s * o.fps);
      summary.far_reaches += plan.far_reaches;
      summary.far_reaches_with_step += plan.far_reaches_with_step;
      if (o.on_take) o.on_take(++done, o.takes);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, o.threads); ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (!first_error.empty()) return make_error(first_error);

  const std::string toml = (std::filesystem::path(o.out_dir) / "dataset.toml").string();
  if (Status s = dataset::write_dataset(toml, describe(o, files)); !s) return s.error();
  return summary;
}

}  // namespace

Result<SessionSummary> write_session(const SessionOptions& o) {
  if (o.takes < 1 || o.takes > 999) return make_error("performer: --takes must be 1..999");
  if (!(o.fps >= 10 && o.fps <= 240)) return make_error("performer: --fps must be 10..240");
  if (o.threads < 0 || o.threads > 256) return make_error("performer: --threads must be 0..256");
  if (Status s = check_replaceable(o.out_dir); !s) return s.error();
  // The takes go into a fresh sibling folder that is swapped in at the end: a killed or failed
  // run leaves the old session whole, never old and new takes mixed.
  auto staged = staging_folder(o.out_dir);
  if (!staged) return staged.error();
  SessionOptions into = o;
  into.out_dir = *staged;
  auto summary = write_session_into(into);
  if (!summary) {
    std::error_code ec;
    std::filesystem::remove_all(*staged, ec);
    return summary.error();
  }
  if (Status s = replace_folder(*staged, o.out_dir); !s) return s.error();
  return summary;
}

}  // namespace kiosk::performer
