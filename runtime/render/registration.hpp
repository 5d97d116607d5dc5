// On-site calibration's solve: where four registration marks printed at known wall positions
// (not necessarily the board's corners: the poster's are inset) were seen in the projector
// image gives the wall -> projector homography, and from it the board corners in projector
// pixels that the renderer takes (ProjectorCalibration). Degenerate placements are refused
// with the marks named, so that the reason can go on the wall.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/result.hpp"
#include "render/projection.hpp"

namespace kiosk::render {

// One mark: its name as printed ("A lower-left"), where it is on the wall and in the image.
struct PlacedMark {
  std::string name;
  Eigen::Vector2d wall_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
};

// The homography through the four marks (direct linear transform in normalised coordinates).
// Refused, naming the marks: non-finite numbers, two marks on the same pixel or the same wall
// spot, three on a line (in the image or on the wall), a quad that is not convex or whose order
// differs between wall and image (marks swapped or mirrored against the print).
Result<Homography> solve_mark_homography(const std::array<PlacedMark, 4>& marks);

// The calibration the renderer takes: the board's corners through that homography, for an
// image of width x height pixels; refused as above, or when a board corner would fall behind
// the projector (w <= 0) or the board homography itself is refused.
Result<ProjectorCalibration> calibration_from_marks(const BoardGeometry& board, const std::array<PlacedMark, 4>& marks,
                                                    int width_px, int height_px);

}  // namespace kiosk::render
