// Anthropometric skeleton (Drillis & Contini 1966 fractions of standing height H).
#include "performer/body.hpp"

namespace kiosk::performer {

Body make_body(double H) {
  Body b;
  b.height_m = H;
  b.upper_arm_m = 0.186 * H;        // shoulder -> elbow
  b.forearm_m = 0.146 * H;          // elbow -> wrist
  b.hand_to_knuckle_m = 0.065 * H;  // wrist -> index knuckle (hand length 0.108 H to the
                                    // middle fingertip, minus the index finger 0.043 H)
  b.index_m = 0.043 * H;            // knuckle -> index tip
  b.thigh_m = 0.245 * H;
  b.shank_m = 0.246 * H;
  b.ankle_height_m = 0.039 * H;
  b.hip_height_m = 0.530 * H;       // hip joint centres
  b.root_height_m = 0.550 * H;      // pelvis centre, a little above the hip joints
  b.shoulder_height_m = 0.818 * H;  // acromion
  b.shoulder_half_width_m = 0.259 * H / 2;
  b.hip_half_width_m = 0.191 * H / 2;
  return b;
}

namespace {

void add(Skeleton& s, const char* name, int parent, Eigen::Vector3f offset, bool end = false) {
  s.names.emplace_back(name);
  s.parents.push_back(parent);
  s.rest_offsets.push_back(offset);
  s.is_end_site.push_back(end);
}

void add_leg(Skeleton& s, const Body& b, bool left) {
  const float H = static_cast<float>(b.height_m);
  const float side = left ? 1.f : -1.f;
  const int hip = s.joint_count();
  add(s, left ? "LeftHip" : "RightHip", kHips,
      {side * float(b.hip_half_width_m), float(b.hip_height_m - b.root_height_m), 0});
  add(s, left ? "LeftKnee" : "RightKnee", hip, {0, -float(b.thigh_m), 0});
  add(s, left ? "LeftAnkle" : "RightAnkle", hip + 1, {0, -float(b.shank_m), 0});
  // Ball of the foot: about 1 cm above the floor, 0.082 H ahead of the ankle (foot length
  // 0.152 H from heel to toe tip, the ankle about a quarter of it from the heel).
  add(s, left ? "LeftToe" : "RightToe", hip + 2, {0, -float(b.ankle_height_m) + 0.010f * H, 0.082f * H});
  add(s, left ? "LeftToe_end" : "RightToe_end", hip + 3, {0, 0, 0.040f * H}, true);
}

}  // namespace

Skeleton make_skeleton(const Body& b) {
  const float H = static_cast<float>(b.height_m);
  Skeleton s;
  add(s, "Hips", -1, {0, 0, 0});
  add(s, "Spine", kHips, {0, 0.040f * H, -0.005f * H});
  add(s, "Chest", kSpine, {0, 0.100f * H, 0.0f});
  add(s, "Neck", kChest, {0, 0.135f * H, -0.005f * H});
  add(s, "Head", kNeck, {0, 0.050f * H, 0.010f * H});
  add(s, "Head_end", kHead, {0, 0.125f * H, 0}, true);
  // Chest at 0.69 H; the collars run to the acromion at 0.818 H, half the biacromial width out.
  const float collar_y = 0.115f * H, collar_x = 0.02f * H;
  const float shoulder_x = float(b.shoulder_half_width_m) - collar_x;
  const float shoulder_y = float(b.shoulder_height_m) - 0.69f * H - collar_y;
  add(s, "LeftCollar", kChest, {collar_x, collar_y, 0});
  add(s, "LeftShoulder", kLeftCollar, {shoulder_x, shoulder_y, 0});
  add(s, "LeftElbow", kLeftShoulder, {0, -float(b.upper_arm_m), 0});
  add(s, "LeftWrist", kLeftElbow, {0, -float(b.forearm_m), 0});
  add(s, "LeftWrist_end", kLeftWrist, {0, -0.108f * H, 0}, true);
  add(s, "RightCollar", kChest, {-collar_x, collar_y, 0});
  add(s, "RightShoulder", kRightCollar, {-shoulder_x, shoulder_y, 0});
  add(s, "RightElbow", kRightShoulder, {0, -float(b.upper_arm_m), 0});
  add(s, "RightWrist", kRightElbow, {0, -float(b.forearm_m), 0});
  add(s, "RightIndex1", kRightWrist, {0, -float(b.hand_to_knuckle_m), 0});
  // Index phalanges: proximal, middle, distal in the ratio 0.44 : 0.30 : 0.26 of the finger.
  add(s, "RightIndex2", kRightIndex1, {0, -0.44f * float(b.index_m), 0});
  add(s, "RightIndex3", kRightIndex2, {0, -0.30f * float(b.index_m), 0});
  add(s, "RightIndex3_end", kRightIndex3, {0, -0.26f * float(b.index_m), 0}, true);
  add_leg(s, b, true);
  add_leg(s, b, false);
  return s;
}

std::vector<std::pair<std::string, std::string>> joint_roles() {
  return {{"pelvis", "Hips"},
          {"spine", "Spine"},
          {"chest", "Chest"},
          {"neck", "Neck"},
          {"head", "Head"},
          {"left_shoulder", "LeftShoulder"},
          {"left_elbow", "LeftElbow"},
          {"left_wrist", "LeftWrist"},
          {"left_hand_tip", "LeftWrist_end"},
          {"right_shoulder", "RightShoulder"},
          {"right_elbow", "RightElbow"},
          {"right_wrist", "RightWrist"},
          {"right_index1", "RightIndex1"},
          {"right_index2", "RightIndex2"},
          {"right_index3", "RightIndex3"},
          {"right_index_tip", "RightIndex3_end"},
          {"left_hip", "LeftHip"},
          {"left_knee", "LeftKnee"},
          {"left_ankle", "LeftAnkle"},
          {"left_toe", "LeftToe"},
          {"right_hip", "RightHip"},
          {"right_knee", "RightKnee"},
          {"right_ankle", "RightAnkle"},
          {"right_toe", "RightToe"}};
}

}  // namespace kiosk::performer
