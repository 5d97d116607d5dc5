#include "human_figure.hpp"

#include <cmath>
#include <string>

namespace kiosk::render::testing {
namespace {

struct JointSpec {
  const char* name;
  const char* parent;
  float x, y, z;  // offset as a fraction of height (x, y) — z in metres at 1.70 m
  bool end_site;
};

// Offsets as fractions of standing height H; the comments give the landmark heights.
constexpr JointSpec kJoints[] = {
    {"Hips", nullptr, 0, 0.547f, 0, false},             // pelvis centre
    {"LeftUpLeg", "Hips", 0.0478f, -0.017f, 0, false},  // hip joint 0.530 H
    {"LeftLeg", "LeftUpLeg", 0, -0.245f, 0, false},     // knee 0.285 H
    {"LeftFoot", "LeftLeg", 0, -0.246f, 0, false},      // ankle 0.039 H
    {"LeftToeBase", "LeftFoot", 0, -0.025f, 0.070f, false},
    {"LeftToeBase_end", "LeftToeBase", 0, 0, 0.035f, true},
    {"RightUpLeg", "Hips", -0.0478f, -0.017f, 0, false},
    {"RightLeg", "RightUpLeg", 0, -0.245f, 0, false},
    {"RightFoot", "RightLeg", 0, -0.246f, 0, false},
    {"RightToeBase", "RightFoot", 0, -0.025f, 0.070f, false},
    {"RightToeBase_end", "RightToeBase", 0, 0, 0.035f, true},
    {"Spine", "Hips", 0, 0.053f, 0, false},
    {"Spine1", "Spine", 0, 0.095f, 0, false},               // chest 0.695 H
    {"Neck", "Spine1", 0, 0.148f, 0, false},                // neck base 0.843 H
    {"Head", "Neck", 0, 0.053f, 0.006f, false},             // skull base 0.896 H
    {"Head_end", "Head", 0, 0.104f, 0, true},               // crown 1.0 H
    {"LeftShoulder", "Spine1", 0.012f, 0.110f, 0, false},   // clavicle root
    {"LeftArm", "LeftShoulder", 0.094f, 0.013f, 0, false},  // shoulder joint 0.818 H
    {"LeftForeArm", "LeftArm", 0.186f, 0, 0, false},        // upper arm 0.186 H
    {"LeftHand", "LeftForeArm", 0.146f, 0, 0, false},       // forearm 0.146 H
    {"LeftHand_end", "LeftHand", 0.080f, 0, 0, true},       // closed hand
    {"RightShoulder", "Spine1", -0.012f, 0.110f, 0, false},
    {"RightArm", "RightShoulder", -0.094f, 0.013f, 0, false},
    {"RightForeArm", "RightArm", -0.186f, 0, 0, false},
    {"RightHand", "RightForeArm", -0.146f, 0, 0, false},
    {"RightHandIndex1", "RightHand", -0.058f, 0, 0.010f, false},  // knuckle
    {"RightHandIndex2", "RightHandIndex1", -0.018f, 0, 0, false},
    {"RightHandIndex3", "RightHandIndex2", -0.013f, 0, 0, false},
    {"RightHandIndex3_end", "RightHandIndex3", -0.012f, 0, 0, true},  // index 0.043 H
};

Eigen::Quaternionf yaw(float rad) { return Eigen::Quaternionf(Eigen::AngleAxisf(rad, Eigen::Vector3f::UnitY())); }

int joint(const Skeleton& s, const char* name) { return *s.find(name); }

// Arms hang a little away from the body; the head and legs rest.
std::vector<Eigen::Quaternionf> relaxed_locals(const Skeleton& s) {
  std::vector<Eigen::Quaternionf> local(s.joint_count(), Eigen::Quaternionf::Identity());
  local[joint(s, "LeftArm")] =
      Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitX(), Eigen::Vector3f(0.2f, -1.0f, 0.06f).normalized());
  local[joint(s, "LeftForeArm")] = Eigen::Quaternionf(Eigen::AngleAxisf(0.25f, Eigen::Vector3f::UnitY()));
  local[joint(s, "RightArm")] =
      Eigen::Quaternionf::FromTwoVectors(-Eigen::Vector3f::UnitX(), Eigen::Vector3f(-0.2f, -1.0f, 0.06f).normalized());
  local[joint(s, "RightForeArm")] = Eigen::Quaternionf(Eigen::AngleAxisf(-0.25f, Eigen::Vector3f::UnitY()));
  return local;
}

}  // namespace

Skeleton make_test_human(float h) {
  Skeleton s;
  for (const JointSpec& j : kJoints) {
    s.names.emplace_back(j.name);
    s.parents.push_back(j.parent ? *s.find(j.parent) : -1);
    s.rest_offsets.emplace_back(j.x * h, j.y * h, j.z * h / 1.70f);
    s.is_end_site.push_back(j.end_site);
  }
  return s;
}

WorldPose pose_from_locals(const Skeleton& s, const Eigen::Vector3f& root_world,
                           const std::vector<Eigen::Quaternionf>& locals) {
  WorldPose out;
  out.positions.resize(s.joint_count());
  out.rotations.resize(s.joint_count());
  local_to_model(s, PoseView{root_world, locals}, out.positions, out.rotations);
  return out;
}

WorldPose standing(const Skeleton& s, const Eigen::Vector3f& root_world) {
  return pose_from_locals(s, root_world, relaxed_locals(s));
}

PointingPose pointing_at(const Skeleton& s, float root_x, float yaw_rad, const Eigen::Vector2f& target_wall,
                         float gap_m) {
  std::vector<Eigen::Quaternionf> local = relaxed_locals(s);
  const Eigen::Quaternionf body = yaw(yaw_rad);
  local[0] = body;
  local[joint(s, "Head")] = yaw(-0.8f * yaw_rad);  // looks back at the visitor
  const int arm = joint(s, "RightArm"), tip = joint(s, "RightHandIndex3_end");
  local[arm] = Eigen::Quaternionf::Identity();
  local[joint(s, "RightForeArm")] = Eigen::Quaternionf::Identity();
  // Rest pose (root at the origin) gives the straight arm's direction and reach.
  WorldPose rest = pose_from_locals(s, Eigen::Vector3f::Zero(), local);
  const Eigen::Vector3f shoulder_from_root = rest.positions[arm];
  const Eigen::Vector3f arm_vector = rest.positions[tip] - rest.positions[arm];
  const float reach = arm_vector.norm();
  // Place the hips so the shoulder is `reach` from the target (fingertip gap_m off the wall).
  const Eigen::Vector3f target(target_wall.x(), target_wall.y(), gap_m);
  const float root_y = s.rest_offsets[0].y();  // hips height when standing
  const Eigen::Vector2f shoulder_xy(root_x + shoulder_from_root.x(), root_y + shoulder_from_root.y());
  const float dxy2 = (target.head<2>() - shoulder_xy).squaredNorm();
  const float dz = std::sqrt(std::max(reach * reach - dxy2, 0.01f));
  const Eigen::Vector3f root(root_x, root_y, gap_m + dz - shoulder_from_root.z());
  const Eigen::Vector3f shoulder = root + shoulder_from_root;
  // Aim: rotate the arm (in its parent's frame) so the shoulder->tip vector meets the target.
  const Eigen::Quaternionf parent = rest.rotations[s.parents[arm]];
  const Eigen::Quaternionf aim = Eigen::Quaternionf::FromTwoVectors(arm_vector, target - shoulder);
  local[arm] = parent.conjugate() * aim * parent;
  PointingPose out;
  out.pose = pose_from_locals(s, root, local);
  out.fingertip_world = out.pose.positions[tip];
  return out;
}

}  // namespace kiosk::render::testing
