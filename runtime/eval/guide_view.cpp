#include "eval/guide_view.hpp"

#include <algorithm>

namespace kiosk::eval {

Result<GuideView> GuideView::make(const Skeleton& skeleton, int pointing_elbow, const Eigen::Vector2f& board_lo,
                                  const Eigen::Vector2f& board_hi, ViewSettings settings) {
  auto body = BodyProjection::make(skeleton, pointing_elbow);
  if (!body) return body.error();
  auto facing = BodyFacing::make(skeleton);
  if (!facing) return facing.error();
  if (!(settings.route_sample_spacing_m > 0) || settings.max_samples < 64)
    return make_error("guide view: a route sample spacing > 0 and at least 64 samples are needed");
  GuideView view(std::move(*body), *facing, settings);
  view.board_lo_ = board_lo;
  view.board_hi_ = board_hi;
  view.samples_.reserve(settings.max_samples);
  return view;
}

void GuideView::set_pose(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Quaternionf> rotations) {
  positions_ = positions;
  rotations_ = rotations;
  body_.project(positions, settings_.projection_direction);
}

float GuideView::route_occluded_share(std::span<const Eigen::Vector3f> leg, std::span<const Eigen::Vector3f> markers) {
  samples_.clear();
  constexpr std::size_t kPerMarker = 17;  // sample_disc: the centre and two rings of 8
  float length = 0;
  for (std::size_t i = 1; i < leg.size(); ++i) length += (leg[i] - leg[i - 1]).head<2>().norm();
  // A segment of length L gives at most L / spacing + 1 samples: keep the whole within capacity.
  std::size_t reserved = markers.size() * kPerMarker + 2 * leg.size() + 1;
  std::size_t room = settings_.max_samples > reserved + 1 ? settings_.max_samples - reserved : 1;
  float spacing = std::max(settings_.route_sample_spacing_m, length / static_cast<float>(room));
  sample_polyline(leg, spacing, samples_);
  for (const Eigen::Vector3f& m : markers)
    if (samples_.size() + kPerMarker <= samples_.capacity())
      sample_disc(m.head<2>(), settings_.marker_radius_m, samples_);
  return body_.covered_share(samples_);
}

bool GuideView::body_on_board() const { return body_.torso_overlaps(board_lo_, board_hi_); }

bool GuideView::faces(const Eigen::Vector3f& visitor_head) const {
  return facing_.faces(positions_, rotations_, visitor_head, settings_.facing);
}

float GuideView::chest_angle_deg(const Eigen::Vector3f& visitor_head) const {
  return facing_.chest_angle_deg(positions_, rotations_, visitor_head);
}

float GuideView::head_angle_deg(const Eigen::Vector3f& visitor_head) const {
  return facing_.head_angle_deg(positions_, rotations_, visitor_head);
}

}  // namespace kiosk::eval
