// The tracker: depth frames in, the visitor on the floor out. Per frame: foreground against
// the background model, blobs, each blob's floor position (median x, z of its points above
// min_point_height_m, moved back by body_half_depth_m away from the camera), the blob in the
// interaction zone nearest the board (smallest z) as the visitor, smoothed with a one-euro
// filter, and presence with hysteresis. create() allocates everything; update() allocates
// nothing and runs in about a millisecond on a 512 x 424 frame (README.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "tracking/background_model.hpp"
#include "tracking/blob_finder.hpp"
#include "tracking/depth_image.hpp"
#include "tracking/one_euro_filter.hpp"
#include "tracking/presence.hpp"
#include "tracking/tracker_settings.hpp"

namespace kiosk::tracking {

// A person the camera sees in this frame (one or more blobs).
struct PersonBlob {
  Eigen::Vector2f floor_xz_m = Eigen::Vector2f::Zero();  // world floor position
  int pixel_count = 0;
  bool in_zone = false;
  // Part of them is outside the image (left or right border): the position is then biased
  // toward the image centre, by up to ~20 cm where half the body is cut off.
  bool at_image_edge = false;
};

struct VisitorEstimate {
  std::int64_t timestamp_ns = 0;  // of the frame
  bool present = false;           // after hysteresis: what the guide reacts to
  bool seen = false;              // someone in the interaction zone in this very frame
  // Smoothed floor position (x, 0, z), world metres; the last known one while not seen.
  Eigen::Vector3f position_world_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f raw_position_world_m = Eigen::Vector3f::Zero();  // this frame's, unsmoothed
  int people_seen = 0;                                             // people anywhere in view
  int blob_pixels = 0;                                             // pixels of the visitor's blob (0 when not seen)
  bool at_image_edge = false;     // the visitor is partly outside the image (PersonBlob)
  bool background_ready = false;  // false while the first frames are learnt
};

class Tracker {
 public:
  static Result<Tracker> create(const TrackerSettings& settings, const DepthIntrinsics& intrinsics,
                                const SensorPose& pose);

  // A frame of other dimensions than create()'s intrinsics is counted in rejected_frames() and
  // treated as one where nobody is seen.
  const VisitorEstimate& update(const DepthImageView& frame);

  const VisitorEstimate& estimate() const { return estimate_; }
  std::span<const PersonBlob> people() const { return {people_.data(), people_count_}; }
  std::uint64_t rejected_frames() const { return rejected_frames_; }

 private:
  Tracker(const TrackerSettings& settings, const DepthIntrinsics& intrinsics, const SensorPose& pose);
  void mark_foreground(std::span<const std::uint16_t> depth_mm);
  void locate_people(std::span<const std::uint16_t> depth_mm, std::span<const Blob> blobs);
  void collect_points(std::span<const std::uint16_t> depth_mm, std::size_t blob_count);
  std::size_t group_blobs(std::size_t blob_count);
  Eigen::Vector2f floor_position(std::size_t first, std::size_t count);
  void follow_visitor(std::int64_t timestamp_ns);

  TrackerSettings settings_;
  DepthIntrinsics intrinsics_;
  Eigen::Vector3f camera_world_m_;
  std::vector<Eigen::Vector3f> ray_world_;  // per pixel, camera-frame z = 1 (depth_m * ray = offset)
  BackgroundModel background_;
  BlobFinder blobs_;
  std::vector<std::uint8_t> mask_;            // 0 background, 1 foreground, 2 in a person's blob
  std::vector<float> point_x_m_, point_z_m_;  // the frame's points above min_point_height_m
  std::vector<std::uint8_t> point_blob_;      // ... and their blobs
  std::size_t point_count_ = 0;
  std::vector<float> sorted_x_m_, sorted_z_m_;  // the same points, person after person
  std::vector<Eigen::Vector2f> blob_sum_xz_m_;  // per blob: sum, then mean of its points
  std::vector<std::size_t> blob_points_;
  std::vector<std::uint8_t> blob_at_edge_;
  std::vector<std::int32_t> person_of_blob_;
  std::vector<std::size_t> person_first_, person_fill_;
  std::vector<PersonBlob> people_;
  std::size_t people_count_ = 0;
  OneEuroFilter filter_x_, filter_z_;
  PresenceHysteresis presence_;
  VisitorEstimate estimate_;
  std::int64_t last_timestamp_ns_ = 0;
  bool was_seen_ = false;
  std::uint64_t rejected_frames_ = 0;
};

}  // namespace kiosk::tracking
