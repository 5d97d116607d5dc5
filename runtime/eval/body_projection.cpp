#include "eval/body_projection.hpp"

#include <algorithm>
#include <cmath>

#include "render/body_parts.hpp"

namespace kiosk::eval {
namespace {

float distance_to_segment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  Eigen::Vector2f ab = b - a;
  float len2 = ab.squaredNorm();
  float t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (p - (a + t * ab)).norm();
}

float cross2(const Eigen::Vector2f& u, const Eigen::Vector2f& v) { return u.x() * v.y() - u.y() * v.x(); }

bool segments_cross(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
                    const Eigen::Vector2f& d) {
  float d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  float d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool below(const Skeleton& s, int joint, int ancestor) {
  for (int j = joint; j >= 0; j = s.parents[static_cast<std::size_t>(j)])
    if (j == ancestor) return true;
  return false;
}

// One radius for a bone's two cross-sections (side and depth at both ends): a round capsule.
float round_radius(const render::BoneShape& s) {
  return 0.25f * (s.side_start_m + s.depth_start_m + s.side_end_m + s.depth_end_m);
}

}  // namespace

Eigen::Vector2f project_onto_wall(const Eigen::Vector3f& p, const Eigen::Vector3f& direction) {
  if (std::abs(direction.z()) < 1e-6f) return {p.x(), p.y()};
  Eigen::Vector3f on_wall = p - direction * (p.z() / direction.z());
  return {on_wall.x(), on_wall.y()};
}

bool covers(const Stadium& s, const Eigen::Vector2f& point) {
  return distance_to_segment(point, s.a, s.b) <= s.radius_m;
}

bool overlaps(const Stadium& s, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) {
  auto inside = [&](const Eigen::Vector2f& p) {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  if (inside(s.a) || inside(s.b)) return true;
  const Eigen::Vector2f corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2f& c = corners[i];
    const Eigen::Vector2f& d = corners[(i + 1) % 4];
    if (segments_cross(s.a, s.b, c, d)) return true;
    // Nearest approach of the two segments: at an end of one of them.
    float gap =
        std::min({distance_to_segment(c, s.a, s.b), distance_to_segment(s.a, c, d), distance_to_segment(s.b, c, d)});
    if (gap <= s.radius_m) return true;
  }
  return false;
}

Result<BodyProjection> BodyProjection::make(const Skeleton& s, int pointing_elbow) {
  if (Status ok = s.validate(); !ok) return make_error("body projection: " + ok.error().message);
  const int n = s.joint_count();
  std::vector<Eigen::Vector3f> rest(static_cast<std::size_t>(n));
  std::vector<Eigen::Quaternionf> rest_rotations(static_cast<std::size_t>(n));
  std::vector<Eigen::Quaternionf> identity(static_cast<std::size_t>(n), Eigen::Quaternionf::Identity());
  local_to_model(s, PoseView{Eigen::Vector3f::Zero(), identity}, rest, rest_rotations);
  float min_y = rest[0].y(), max_y = min_y;
  for (const auto& p : rest) min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
  const float height = max_y - min_y;
  if (!(height > 0.2f))
    return make_error("body projection: the rest pose is " + std::to_string(height) +
                      " m tall; expected a standing figure in metres");
  const float scale = height / 1.70f;  // body_parts' thicknesses are for a 1.70 m figure
  BodyProjection body;
  for (int j = 1; j < n; ++j) {
    int parent = s.parents[static_cast<std::size_t>(j)];
    float length = (rest[j] - rest[parent]).norm();
    render::BodyPart part = render::classify_bone(s, parent, j);
    if (part == render::BodyPart::kNone || length < 1e-3f) continue;
    render::BoneShape shape =
        render::bone_shape(part, (rest[parent].y() - min_y) / height, (rest[j].y() - min_y) / height, length);
    Bone bone;
    bone.parent = parent;
    bone.child = j;
    bone.radius_m = round_radius(shape) * scale;
    bone.torso =
        part == render::BodyPart::kTorso || part == render::BodyPart::kLowerTorso || part == render::BodyPart::kPelvis;
    bone.excepted = pointing_elbow >= 0 && below(s, parent, pointing_elbow);
    body.bones_.push_back(bone);
  }
  body.projected_.resize(body.bones_.size());
  return body;
}

void BodyProjection::project(std::span<const Eigen::Vector3f> p, const Eigen::Vector3f& direction) {
  for (std::size_t i = 0; i < bones_.size(); ++i)
    projected_[i] = {project_onto_wall(p[static_cast<std::size_t>(bones_[i].parent)], direction),
                     project_onto_wall(p[static_cast<std::size_t>(bones_[i].child)], direction), bones_[i].radius_m};
}

float BodyProjection::covered_share(std::span<const Eigen::Vector2f> points) const {
  if (points.empty()) return 0;
  std::size_t covered = 0;
  for (const Eigen::Vector2f& point : points)
    for (std::size_t i = 0; i < bones_.size(); ++i)
      if (!bones_[i].excepted && covers(projected_[i], point)) {
        ++covered;
        break;
      }
  return static_cast<float>(covered) / static_cast<float>(points.size());
}

bool BodyProjection::torso_overlaps(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) const {
  for (std::size_t i = 0; i < bones_.size(); ++i)
    if (bones_[i].torso && overlaps(projected_[i], lo, hi)) return true;
  return false;
}

void sample_polyline(std::span<const Eigen::Vector3f> polyline, float spacing_m, std::vector<Eigen::Vector2f>& out) {
  if (polyline.empty()) return;
  out.emplace_back(polyline[0].x(), polyline[0].y());
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    Eigen::Vector2f a(polyline[i - 1].x(), polyline[i - 1].y()), b(polyline[i].x(), polyline[i].y());
    int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_m)));
    for (int k = 1; k <= steps; ++k) out.push_back(a + (b - a) * (static_cast<float>(k) / static_cast<float>(steps)));
  }
}

void sample_disc(const Eigen::Vector2f& centre, float radius_m, std::vector<Eigen::Vector2f>& out) {
  out.push_back(centre);
  for (float ring : {0.5f, 1.0f})
    for (int k = 0; k < 8; ++k) {
      float a = static_cast<float>(k) * static_cast<float>(M_PI) / 4.0f;
      out.push_back(centre + ring * radius_m * Eigen::Vector2f(std::cos(a), std::sin(a)));
    }
}

}  // namespace kiosk::eval
