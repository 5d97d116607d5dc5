// SimDepthSource: hal::DepthSource that renders the scenario's people (body_model.hpp) over a
// static room (floor y = 0, wall z = 0, optional side and back walls) by casting one ray per
// pixel, as a Kinect v2 would see them: depth in mm along the optical axis, Gaussian noise
// growing with depth, invalid pixels (0) beyond the range, at depth edges and at random.
// Per-pixel rays and the room's depth are computed once; a frame casts rays only inside each
// body part's screen bounding box. Deterministic: frame k of a seed is always the same.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hal/depth_source.hpp"
#include "hal/sim/scenario.hpp"

namespace kiosk::hal::sim {

struct SimDepthSettings {
  float min_range_m = 0.5f;    // nearer than this: no reading (Kinect v2: 0.5 m)
  float max_range_m = 4.5f;    // farther than this: no reading
  float noise_base_mm = 1.5f;  // sigma = noise_base_mm + noise_per_m2_mm * depth_m^2
  float noise_per_m2_mm = 1.5f;
  float edge_jump_m = 0.05f;        // a neighbour this much nearer or farther makes an edge pixel
  float edge_invalid_share = 0.5f;  // share of edge pixels that read 0 (mixed returns)
  float dropout_share = 0.002f;     // share of all pixels that read 0
  bool noise = true;                // false: exact depths (still rounded to mm), no dropouts
};

class SimDepthSource final : public DepthSource {
 public:
  static Result<std::unique_ptr<SimDepthSource>> create(const Scenario& scenario,
                                                        const tracking::DepthIntrinsics& intrinsics,
                                                        const tracking::SensorPose& pose,
                                                        const SimDepthSettings& settings = {});

  tracking::DepthIntrinsics intrinsics() const override { return intrinsics_; }
  tracking::SensorPose pose() const override { return pose_; }
  // Renders the scene at now_ns into `out` (which must have been allocated with intrinsics()),
  // stamps it with now_ns and the next sequence number. Never waits.
  Result<bool> read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) override;

  // The scene at t_s into depth_mm (width * height values); frame_index picks the noise.
  void render(double t_s, std::uint64_t frame_index, std::span<std::uint16_t> depth_mm);

 private:
  SimDepthSource() = default;
  void precompute_rays();
  void precompute_room(const Room& room);
  void cast_person(const Eigen::Vector2f& floor_xz_m, float height_m);
  template <class Prepared, class Hit>
  void cast_box(const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max, const Prepared& p, Hit hit);
  void write_pixels(std::uint64_t frame_index, std::span<std::uint16_t> depth_mm) const;

  Scenario scenario_;
  tracking::DepthIntrinsics intrinsics_;
  tracking::SensorPose pose_;
  SimDepthSettings settings_;
  Eigen::Vector3f camera_world_m_;
  std::vector<Eigen::Vector3f> ray_world_;  // per pixel, camera-frame z = 1
  std::vector<float> ray_length2_;          // |ray_world_|^2
  std::vector<float> room_depth_m_;         // the empty room (kNoHit where no surface)
  std::vector<float> depth_m_;              // the frame being rendered
  std::uint64_t sequence_ = 0;
};

}  // namespace kiosk::hal::sim
