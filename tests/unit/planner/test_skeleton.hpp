// A small standing human for planner tests: hips at 0.9 m, arms hanging, the right hand with a
// thumb and an index finger ending in a fingertip end site. Facing +z (out of the wall).
#pragma once

#include "skeleton/skeleton.hpp"

namespace kiosk::testing {

inline Skeleton small_human() {
  Skeleton s;
  auto add = [&](const char* name, int parent, Eigen::Vector3f offset, bool end = false) {
    s.names.push_back(name);
    s.parents.push_back(parent);
    s.rest_offsets.push_back(offset);
    s.is_end_site.push_back(end);
    return s.joint_count() - 1;
  };
  int hips = add("Hips", -1, {0, 0, 0});
  int chest = add("Chest", hips, {0, 0.45f, 0});
  int neck = add("Neck", chest, {0, 0.1f, 0});
  int head = add("Head", neck, {0, 0.12f, 0});
  add("Head_end", head, {0, 0.15f, 0}, true);
  int rclav = add("RightClavicle", chest, {-0.03f, 0.05f, 0});
  int rsh = add("RightShoulder", rclav, {-0.16f, 0, 0});
  int rel = add("RightElbow", rsh, {0, -0.32f, 0});
  int rwr = add("RightWrist", rel, {0, -0.25f, 0});
  int thumb = add("RightThumb", rwr, {0.02f, -0.03f, 0.02f});
  add("RightThumb_end", thumb, {0, -0.04f, 0}, true);
  int index = add("RightIndex1", rwr, {0, -0.1f, 0});
  add("RightIndex_end", index, {0, -0.07f, 0}, true);
  int lclav = add("LeftClavicle", chest, {0.03f, 0.05f, 0});
  int lsh = add("LeftShoulder", lclav, {0.16f, 0, 0});
  int lel = add("LeftElbow", lsh, {0, -0.32f, 0});
  add("LeftElbow_end", lel, {0, -0.25f, 0}, true);
  int rhip = add("RightHip", hips, {-0.09f, 0, 0});
  add("RightKnee_end", rhip, {0, -0.88f, 0}, true);
  return s;
}

}  // namespace kiosk::testing
