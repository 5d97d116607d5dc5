#include "eval/facing.hpp"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "render/body_parts.hpp"

namespace kiosk::eval {
namespace {

float angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0f / static_cast<float>(M_PI);
}

// The rest pose's forward: the feet's heel-to-toe directions, flattened and averaged.
Eigen::Vector3f rest_forward(const Skeleton& s, const std::vector<Eigen::Vector3f>& p) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int j = 1; j < s.joint_count(); ++j) {
    if (render::classify_bone(s, s.parents[j], j) != render::BodyPart::kFoot) continue;
    Eigen::Vector3f d = p[j] - p[s.parents[j]];
    d.y() = 0;
    if (d.norm() > 1e-4f) sum += d.normalized();
  }
  return sum.norm() > 0.5f ? Eigen::Vector3f(sum.normalized()) : Eigen::Vector3f::UnitZ();
}

}  // namespace

Result<BodyFacing> BodyFacing::make(const Skeleton& s) {
  if (Status ok = s.validate(); !ok) return make_error("body facing: " + ok.error().message);
  BodyFacing f;
  for (int j = 1; j < s.joint_count() && f.chest_ < 0; ++j) {
    render::BodyPart part = render::classify_bone(s, s.parents[j], j);
    if (part == render::BodyPart::kClavicle || part == render::BodyPart::kUpperArm) f.chest_ = s.parents[j];
  }
  for (int j = 0; j < s.joint_count() && f.head_ < 0; ++j) {
    std::string lower = s.names[j];
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!s.is_end_site[j] && lower.find("head") != std::string::npos) f.head_ = j;
  }
  if (f.chest_ < 0) return make_error("body facing: no arm hangs from a chest joint in the skeleton");
  if (f.head_ < 0) return make_error("body facing: the skeleton has no head joint");
  std::size_t n = static_cast<std::size_t>(s.joint_count());
  std::vector<Eigen::Vector3f> rest(n);
  std::vector<Eigen::Quaternionf> rest_rotations(n), identity(n, Eigen::Quaternionf::Identity());
  local_to_model(s, PoseView{Eigen::Vector3f::Zero(), identity}, rest, rest_rotations);
  Eigen::Vector3f forward = rest_forward(s, rest);
  f.chest_forward_local_ = rest_rotations[f.chest_].conjugate() * forward;
  f.head_forward_local_ = rest_rotations[f.head_].conjugate() * forward;
  return f;
}

float BodyFacing::chest_angle_deg(std::span<const Eigen::Vector3f> p, std::span<const Eigen::Quaternionf> r,
                                  const Eigen::Vector3f& target) const {
  Eigen::Vector3f forward = r[chest_] * chest_forward_local_;
  Eigen::Vector3f to = target - p[chest_];
  forward.y() = 0;
  to.y() = 0;
  return angle_deg(forward, to);
}

float BodyFacing::head_angle_deg(std::span<const Eigen::Vector3f> p, std::span<const Eigen::Quaternionf> r,
                                 const Eigen::Vector3f& target) const {
  return angle_deg(r[head_] * head_forward_local_, target - p[head_]);
}

bool BodyFacing::faces(std::span<const Eigen::Vector3f> p, std::span<const Eigen::Quaternionf> r,
                       const Eigen::Vector3f& visitor_head, const FacingLimits& limits) const {
  return chest_angle_deg(p, r, visitor_head) <= limits.chest_deg &&
         head_angle_deg(p, r, visitor_head) <= limits.gaze_deg;
}

}  // namespace kiosk::eval
