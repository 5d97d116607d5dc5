// Projection: the scene is drawn in world metres, orthographically onto the wall plane z = 0
// (a point (x, y, z) lands where (x, y) is on the wall), then warped to projector pixels by the
// homography that takes the board's 4 corners to where the calibration says they fall in the
// projector image. Pixels: x right, y down, origin at the top-left corner of the image.
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/result.hpp"
#include "render/gpu_types.hpp"

namespace kiosk::render {

// The printed wall map, in wall metres (DESIGN.md §5: lower-left (0, 0.9), 1.2 x 0.9 m).
struct BoardGeometry {
  Eigen::Vector2d lower_left_wall_m{0.0, 0.9};
  double width_m = 1.2;
  double height_m = 0.9;
  // Lower-left, lower-right, upper-right, upper-left.
  std::array<Eigen::Vector2d, 4> corners_wall_m() const;
};

// Where the board's corners (same order as BoardGeometry::corners_wall_m) fall in the projector
// image, in pixels, and the image size.
struct ProjectorCalibration {
  std::array<Eigen::Vector2d, 4> board_corners_px;
  int width_px = 1920;
  int height_px = 1080;
};

// A 3x3 homography wall (x, y metres) -> projector pixels, normalised so that w = 1 at the
// board centre (the depth mapping relies on w staying near 1).
struct Homography {
  Eigen::Matrix3d wall_to_px = Eigen::Matrix3d::Identity();

  Eigen::Vector2d to_px(const Eigen::Vector2d& wall_m) const;
  Eigen::Vector2d to_wall(const Eigen::Vector2d& px) const;
  // The 4x4 for the vertex shaders: world (x, y, z, 1) -> clip space of a viewport of
  // width x height pixels. Depth: z_ndc = -depth_scale * z / w (nearer the viewer is smaller).
  glm::mat4 wall_to_clip(int width_px, int height_px, float depth_scale = 0.25f) const;
  // True when the warp mirrors the image (front faces then wind clockwise on screen).
  bool mirrored() const;
};

// Solves the homography from 4 point pairs. Refuses, naming the problem: non-finite
// coordinates, an image size <= 0, two corners closer than 1 px, three corners on a line, a
// self-intersecting or non-convex corner quad (corners out of order), or a board of zero size.
Result<Homography> solve_board_homography(const BoardGeometry& board, const ProjectorCalibration& calibration);

// A calibration that frames the wall rectangle [min, max] (metres) into the whole image,
// centred, keeping metres square: what a perfectly aligned projector would see. Used by tests,
// the preview tool and as the starting point of a calibration session.
ProjectorCalibration framing_calibration(const BoardGeometry& board, const Eigen::Vector2d& stage_min_wall_m,
                                         const Eigen::Vector2d& stage_max_wall_m, int width_px, int height_px);

// The default stage: the board, the guide standing life-size to its right, feet on the floor,
// the destination list to its left (x -1.18..2.38 m, y 0..2 m for a 16:9 image).
ProjectorCalibration default_stage_calibration(const BoardGeometry& board, int width_px, int height_px);

}  // namespace kiosk::render
