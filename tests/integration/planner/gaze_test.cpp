// Head gaze on the default content: the face turns toward what it is asked to look at, never
// further than the neck's range from where the capture had it, and no faster than its limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "default_content.hpp"
#include "planner/gaze.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::planner {
namespace {

using testing::default_content;

constexpr float kDt = 1.0f / 30.0f;

// One captured frame, posed: local rotations and their forward kinematics.
struct Posed {
  explicit Posed(const motion::MotionDatabase& db, std::uint32_t frame)
      : db(&db), local(db.joint_count()), positions(db.joint_count()), rotations(db.joint_count()) {
    root = db.decode_pose(frame, local).root_position;
    fk();
  }
  void fk() { local_to_model(db->skeleton(), {root, local}, positions, rotations); }

  const motion::MotionDatabase* db;
  Eigen::Vector3f root;
  std::vector<Eigen::Quaternionf> local;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Quaternionf> rotations;
};

int head_joint(const motion::MotionDatabase& db) { return db.skeleton().find("Head").value(); }

float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f));
}

// Where the face points, and the angle from there to `target`, after `ticks` of gaze on a
// fixed captured frame.
struct Looked {
  Eigen::Vector3f face;
  float off_target_rad;
  float max_step_rad;  // the largest change of the face's direction from one tick to the next
};

Looked look(std::uint32_t frame, const Eigen::Vector3f& target, int ticks) {
  const auto& db = default_content().motion;
  Gaze gaze;
  gaze.init(db);
  const int head = head_joint(db);
  Posed captured(db, frame);
  Eigen::Vector3f last_face = gaze.face_forward(captured.rotations[head]);
  float max_step = 0;
  Posed p(db, frame);
  for (int t = 0; t < ticks; ++t) {
    p = Posed(db, frame);  // the captured frame again, as playback decodes it every tick
    gaze.apply(target, kDt, p.local, p.positions, p.rotations);
    p.fk();
    const Eigen::Vector3f face = gaze.face_forward(p.rotations[head]);
    max_step = std::max(max_step, angle_between(face, last_face));
    last_face = face;
  }
  const Eigen::Vector3f face = gaze.face_forward(p.rotations[head]);
  return {face, angle_between(face, target - p.positions[head]), max_step};
}

std::uint32_t a_standing_frame() {
  const auto frames = default_content().motion.explain_state().value().graph_frames;
  return frames[frames.size() / 2];
}

TEST(Gaze, FindsTheHeadOfTheDefaultSkeleton) {
  Gaze gaze;
  gaze.init(default_content().motion);
  EXPECT_TRUE(gaze.enabled());
}

// The captured standing frame the tests turn the head of: where its eyes are, where its face points.
struct Standing {
  Standing() : frame(a_standing_frame()), pose(default_content().motion, frame) {
    Gaze probe;
    probe.init(default_content().motion);
    const int head = head_joint(default_content().motion);
    eyes = pose.positions[head];
    face = probe.face_forward(pose.rotations[head]);
  }
  std::uint32_t frame;
  Posed pose;
  Eigen::Vector3f eyes, face;
};

// A point 2 m from the eyes, `yaw_rad` to the side of where the captured face points.
Eigen::Vector3f beside_the_face(const Standing& s, float yaw_rad) {
  return s.eyes + 2.0f * (Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitY()) * s.face);
}

TEST(Gaze, TurnsTheFaceTowardTheVisitor) {
  const Standing s;
  // A visitor 40 degrees to one side of where the face points: within the neck's range.
  const Eigen::Vector3f visitor = beside_the_face(s, 0.7f);
  const float before = angle_between(s.face, visitor - s.eyes);
  const Looked after = look(s.frame, visitor, 60);
  EXPECT_LT(after.off_target_rad, 0.5f * before) << "before " << before << " rad";
}

TEST(Gaze, StaysWithinTheNecksRangeOfTheCapturedHead) {
  const Standing s;
  const GazeSettings settings;
  // Straight behind the guide (through the wall) and straight up: far outside any neck's reach.
  for (const Eigen::Vector3f& target :
       {Eigen::Vector3f(s.eyes - 3.0f * s.face), Eigen::Vector3f(s.eyes + Eigen::Vector3f(0, 5, 0))}) {
    const Looked l = look(s.frame, target, 90);
    EXPECT_LE(angle_between(l.face, s.face), settings.max_angle_rad + 0.02f);
  }
}

TEST(Gaze, TurnsNoFasterThanItsSpeedLimit) {
  const Standing s;
  const GazeSettings settings;
  // A turn of 50 degrees the other way: more than one tick's worth at the speed limit.
  const Looked l = look(s.frame, beside_the_face(s, -0.87f), 30);
  EXPECT_LE(l.max_step_rad, settings.max_speed_rad_s * kDt + 0.01f);
}

}  // namespace
}  // namespace kiosk::planner
