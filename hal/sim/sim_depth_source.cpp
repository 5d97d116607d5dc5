#include "hal/sim/sim_depth_source.hpp"

#include <algorithm>
#include <cmath>

#include "core/random.hpp"
#include "hal/sim/gaussian_table.hpp"
#include "hal/sim/ray_cast.hpp"

namespace kiosk::hal::sim {
namespace {

constexpr float kNearPlaneM = 0.05f;

// Depth of the plane n . p = d along ray rd from o, or kNoHit.
float plane_hit(const Eigen::Vector3f& o, const Eigen::Vector3f& rd, const Eigen::Vector3f& n, float d) {
  const float denom = n.dot(rd);
  if (std::abs(denom) < 1e-9f) return kNoHit;
  const float t = (d - n.dot(o)) / denom;
  return t > 0 ? t : kNoHit;
}

// Pixel rectangle [u0, u1) x [v0, v1) a world box covers on screen (the whole image when part
// of it is behind the camera).
struct PixelRect {
  int u0, u1, v0, v1;
};

PixelRect project_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const tracking::SensorPose& pose,
                      const tracking::DepthIntrinsics& in) {
  const Eigen::Isometry3f world_to_camera = pose.camera_to_world.inverse();
  float u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3f p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector3f c = world_to_camera * p;
    if (c.z() < kNearPlaneM) return {0, in.width_px, 0, in.height_px};
    const float u = in.fx_px * c.x() / c.z() + in.cx_px, v = in.fy_px * c.y() / c.z() + in.cy_px;
    u_min = std::min(u_min, u), u_max = std::max(u_max, u), v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  }
  auto clamp_to = [](float x, int n) { return static_cast<int>(std::clamp(x, 0.0f, static_cast<float>(n))); };
  return {clamp_to(std::floor(u_min) - 1, in.width_px), clamp_to(std::ceil(u_max) + 2, in.width_px),
          clamp_to(std::floor(v_min) - 1, in.height_px), clamp_to(std::ceil(v_max) + 2, in.height_px)};
}

bool valid_intrinsics(const tracking::DepthIntrinsics& in) {
  return in.width_px > 1 && in.height_px > 1 && in.width_px <= 4096 && in.height_px <= 4096 && in.fx_px > 0 &&
         in.fy_px > 0;
}

}  // namespace

Result<std::unique_ptr<SimDepthSource>> SimDepthSource::create(const Scenario& scenario,
                                                               const tracking::DepthIntrinsics& intrinsics,
                                                               const tracking::SensorPose& pose,
                                                               const SimDepthSettings& settings) {
  if (!valid_intrinsics(intrinsics))
    return make_error("sim depth camera: intrinsics " + std::to_string(intrinsics.width_px) + " x " +
                      std::to_string(intrinsics.height_px) + " px, fx " + std::to_string(intrinsics.fx_px) +
                      ": not a camera");
  std::unique_ptr<SimDepthSource> source(new SimDepthSource());
  source->scenario_ = scenario;
  source->intrinsics_ = intrinsics;
  source->pose_ = pose;
  source->settings_ = settings;
  source->camera_world_m_ = pose.camera_to_world.translation();
  source->precompute_rays();
  source->precompute_room(scenario.room);
  source->depth_m_.resize(source->room_depth_m_.size());
  return source;
}

void SimDepthSource::precompute_rays() {
  const auto& in = intrinsics_;
  ray_world_.resize(static_cast<std::size_t>(in.width_px) * static_cast<std::size_t>(in.height_px));
  ray_length2_.resize(ray_world_.size());
  const Eigen::Matrix3f r = pose_.camera_to_world.linear();
  for (int v = 0; v < in.height_px; ++v)
    for (int u = 0; u < in.width_px; ++u) {
      const std::size_t i =
          static_cast<std::size_t>(v) * static_cast<std::size_t>(in.width_px) + static_cast<std::size_t>(u);
      ray_world_[i] = r * Eigen::Vector3f((static_cast<float>(u) - in.cx_px) / in.fx_px,
                                          (static_cast<float>(v) - in.cy_px) / in.fy_px, 1.0f);
      ray_length2_[i] = ray_world_[i].squaredNorm();
    }
}

void SimDepthSource::precompute_room(const Room& room) {
  room_depth_m_.assign(ray_world_.size(), kNoHit);
  const Eigen::Vector3f& o = camera_world_m_;
  for (std::size_t i = 0; i < ray_world_.size(); ++i) {
    const Eigen::Vector3f& rd = ray_world_[i];
    float t =
        std::min(plane_hit(o, rd, Eigen::Vector3f::UnitY(), 0.0f), plane_hit(o, rd, Eigen::Vector3f::UnitZ(), 0.0f));
    if (room.side_walls) {
      t = std::min(t, plane_hit(o, rd, Eigen::Vector3f::UnitX(), room.side_wall_x_min_m));
      t = std::min(t, plane_hit(o, rd, Eigen::Vector3f::UnitX(), room.side_wall_x_max_m));
    }
    if (room.back_wall_z_m > 0) t = std::min(t, plane_hit(o, rd, Eigen::Vector3f::UnitZ(), room.back_wall_z_m));
    room_depth_m_[i] = t;
  }
}

template <class Prepared, class Hit>
void SimDepthSource::cast_box(const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max, const Prepared& p,
                              Hit hit) {
  const PixelRect rect = project_box(box_min, box_max, pose_, intrinsics_);
  const auto width = static_cast<std::size_t>(intrinsics_.width_px);
  for (int v = rect.v0; v < rect.v1; ++v) {
    std::size_t i = static_cast<std::size_t>(v) * width + static_cast<std::size_t>(rect.u0);
    for (int u = rect.u0; u < rect.u1; ++u, ++i) {
      const float t = hit(p, i);
      if (t < depth_m_[i]) depth_m_[i] = t;
    }
  }
}

void SimDepthSource::cast_person(const Eigen::Vector2f& floor_xz_m, float height_m) {
  const Body body = make_body(floor_xz_m, height_m);
  for (const Capsule& c : body.capsules) {
    const Eigen::Vector3f r = Eigen::Vector3f::Constant(c.radius_m);
    cast_box(c.a_world_m.cwiseMin(c.b_world_m) - r, c.a_world_m.cwiseMax(c.b_world_m) + r,
             PreparedCapsule(c, camera_world_m_),
             [&](const PreparedCapsule& p, std::size_t i) { return p.hit(ray_world_[i], ray_length2_[i]); });
  }
  for (const Ellipsoid& e : body.ellipsoids)
    cast_box(e.center_world_m - e.radii_m, e.center_world_m + e.radii_m, PreparedEllipsoid(e, camera_world_m_),
             [&](const PreparedEllipsoid& p, std::size_t i) { return p.hit(ray_world_[i]); });
}

void SimDepthSource::write_pixels(std::uint64_t frame_index, std::span<std::uint16_t> depth_mm) const {
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  const SimDepthSettings& s = settings_;
  const auto dropout_below = static_cast<std::uint32_t>(s.dropout_share * 65536.0f);
  const auto edge_below = static_cast<std::uint32_t>(s.edge_invalid_share * 65536.0f);
  std::uint64_t rng = scenario_.seed * 0x9e3779b97f4a7c15ull ^ (frame_index + 1) * 0xd1b54a32d192ed03ull;
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * static_cast<std::size_t>(w);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = row + static_cast<std::size_t>(u);
      const float z = depth_m_[i];
      if (!(z >= s.min_range_m && z <= s.max_range_m)) {
        depth_mm[i] = 0;
        continue;
      }
      if (!s.noise) {
        depth_mm[i] = static_cast<std::uint16_t>(std::lround(z * 1000.0f));
        continue;
      }
      const std::uint64_t word = splitmix64_next(rng);
      const auto pick = static_cast<std::uint32_t>(word & 0xffff);
      const auto pick_edge = static_cast<std::uint32_t>((word >> 16) & 0xffff);
      const bool edge = (u + 1 < w && std::abs(depth_m_[i + 1] - z) > s.edge_jump_m) ||
                        (u > 0 && std::abs(depth_m_[i - 1] - z) > s.edge_jump_m) ||
                        (v + 1 < h && std::abs(depth_m_[i + static_cast<std::size_t>(w)] - z) > s.edge_jump_m) ||
                        (v > 0 && std::abs(depth_m_[i - static_cast<std::size_t>(w)] - z) > s.edge_jump_m);
      if (pick < dropout_below || (edge && pick_edge < edge_below)) {
        depth_mm[i] = 0;
        continue;
      }
      const float sigma_mm = s.noise_base_mm + s.noise_per_m2_mm * z * z;
      const float mm = z * 1000.0f + sigma_mm * standard_normal(word);
      depth_mm[i] = static_cast<std::uint16_t>(std::clamp(std::lround(mm), 1L, 65535L));
    }
  }
}

void SimDepthSource::render(double t_s, std::uint64_t frame_index, std::span<std::uint16_t> depth_mm) {
  std::copy(room_depth_m_.begin(), room_depth_m_.end(), depth_m_.begin());
  for (const Person& person : scenario_.people) {
    Eigen::Vector2f floor_xz_m;
    if (person_floor_at(person, t_s, &floor_xz_m)) cast_person(floor_xz_m, person.height_m);
  }
  write_pixels(frame_index, depth_mm);
}

Result<bool> SimDepthSource::read_frame(std::int64_t now_ns, std::int64_t /*deadline_ns*/, tracking::DepthImage& out) {
  if (out.depth_mm.size() != depth_m_.size())
    return make_error("sim depth camera: frame buffer has " + std::to_string(out.depth_mm.size()) +
                      " pixels, the camera " + std::to_string(depth_m_.size()));
  out.intrinsics = intrinsics_;
  out.timestamp_ns = now_ns;
  out.sequence = sequence_++;
  render(static_cast<double>(now_ns) * 1e-9, out.sequence, out.depth_mm);
  return true;
}

}  // namespace kiosk::hal::sim
