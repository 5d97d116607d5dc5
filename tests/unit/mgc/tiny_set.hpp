// Small synthetic motion sets for the mgc and motion tests: a 4-joint arm (root, shoulder,
// elbow, fingertip end site) whose joint angles follow given per-frame values.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mgc/motion_set.hpp"

namespace kiosk::mgc::testing {

inline Skeleton arm_skeleton() {
  Skeleton s;
  s.names = {"Root", "Shoulder", "Elbow", "Tip_end"};
  s.parents = {-1, 0, 1, 2};
  s.rest_offsets = {{0, 0, 0}, {0, 1.4f, 0}, {0.3f, 0, 0}, {0.35f, 0, 0}};
  s.is_end_site = {false, false, false, true};
  return s;
}

// One frame per element of `angles` (shoulder yaw, elbow bend in radians, root x in metres).
struct ArmFrame {
  float shoulder_rad, elbow_rad, root_x_m;
};

inline Clip arm_clip(const std::vector<ArmFrame>& frames) {
  Clip c;
  c.skeleton = arm_skeleton();
  c.fps = 30;
  for (const ArmFrame& f : frames) {
    c.root_positions.emplace_back(f.root_x_m, 0.0f, 0.5f);
    c.local_rotations.push_back(Eigen::Quaternionf::Identity());
    c.local_rotations.emplace_back(Eigen::AngleAxisf(f.shoulder_rad, Eigen::Vector3f::UnitY()));
    c.local_rotations.emplace_back(Eigen::AngleAxisf(f.elbow_rad, Eigen::Vector3f::UnitZ()));
    c.local_rotations.push_back(Eigen::Quaternionf::Identity());
  }
  return c;
}

inline std::vector<ArmFrame> random_frames(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<ArmFrame> out;
  for (int i = 0; i < n; ++i) out.push_back({u(rng), u(rng), 0.3f * u(rng)});
  return out;
}

// A smooth motion: slow sines with incommensurate periods.
inline std::vector<ArmFrame> smooth_frames(int n, float phase) {
  std::vector<ArmFrame> out;
  for (int i = 0; i < n; ++i) {
    const float t = static_cast<float>(i) / 30.0f + phase;
    out.push_back({0.8f * std::sin(1.3f * t), 0.6f + 0.5f * std::sin(2.1f * t), 0.2f * std::sin(0.7f * t)});
  }
  return out;
}

inline MotionSet empty_set(std::vector<std::string> states = {"explain"}) {
  MotionSet set;
  set.state_names = std::move(states);
  set.explain_state = 0;
  set.fingertip_joint = 3;
  return set;
}

inline void add_take(MotionSet& set, const std::string& name, const Clip& clip, int state = 0) {
  TakeFrames t;
  t.name = name;
  t.clip = &clip;
  t.state.assign(static_cast<std::size_t>(clip.frame_count()), state);
  (void)append_take(set, t);
  set.source_takes.push_back(name);
}

}  // namespace kiosk::mgc::testing
