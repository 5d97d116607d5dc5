// A small human skeleton built in code for the renderer's tests, benchmarks and the preview's
// demo mode: CMU-style joint names, T-pose facing +z, metres, proportions of a 1.70 m adult
// (Drillis & Contini, reference/human-motion.md), a right index finger chain ending in a
// fingertip end site. And poses of it in the world frame of DESIGN.md §5.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "render/character_renderer.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render::testing {

Skeleton make_test_human(float height_m = 1.70f);

// Joint transforms in the world frame; view() hands them to the renderer.
struct WorldPose {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Quaternionf> rotations;
  CharacterPose view() const { return {positions, rotations}; }
};

// Forward kinematics of local rotations with the root at root_world.
WorldPose pose_from_locals(const Skeleton& skeleton, const Eigen::Vector3f& root_world,
                           const std::vector<Eigen::Quaternionf>& local_rotations);

struct PointingPose {
  WorldPose pose;
  Eigen::Vector3f fingertip_world;  // where the right index fingertip ended up
};

// The guide standing with its hips at (root_x, -, z chosen so the straight right arm reaches
// the wall), turned by yaw_rad about +y (0 faces the room), pointing with the right index
// finger at target_wall (x, y on the wall); the fingertip stops `gap_m` in front of the wall.
// The left arm hangs, the head turns back toward the room.
PointingPose pointing_at(const Skeleton& skeleton, float root_x, float yaw_rad, const Eigen::Vector2f& target_wall,
                         float gap_m = 0.015f);

// Standing still, arms hanging, at root_world, facing the room.
WorldPose standing(const Skeleton& skeleton, const Eigen::Vector3f& root_world);

}  // namespace kiosk::render::testing
