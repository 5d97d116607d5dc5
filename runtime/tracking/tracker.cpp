#include "tracking/tracker.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::tracking {
namespace {

constexpr std::uint8_t kPerson = 2;

std::size_t pixel_count(const DepthIntrinsics& in) {
  return static_cast<std::size_t>(in.width_px) * static_cast<std::size_t>(in.height_px);
}

constexpr std::size_t kMedianSamples = 4096;

// The median of values, of every k-th of them when there are more than kMedianSamples (the
// values are reordered).
float median(std::span<float> values) {
  if (values.size() > kMedianSamples) {
    const std::size_t stride = values.size() / kMedianSamples + 1;
    std::size_t kept = 0;
    for (std::size_t j = 0; j < values.size(); j += stride) values[kept++] = values[j];
    values = values.first(kept);
  }
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Per pixel, the depth beyond which a reading is below min_height_m (floor): never foreground.
std::vector<std::uint16_t> floor_caps_mm(const Eigen::Vector3f& camera_world_m, std::span<const Eigen::Vector3f> rays,
                                         float min_height_m) {
  std::vector<std::uint16_t> caps(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    // camera_y + depth * ray_y > min_height  <=>  depth < (min_height - camera_y) / ray_y when ray_y < 0
    const float ray_y = rays[i].y();
    const float cap_m =
        ray_y < 0 ? (min_height_m - camera_world_m.y()) / ray_y : (camera_world_m.y() > min_height_m ? 65.535f : 0.0f);
    caps[i] = static_cast<std::uint16_t>(std::clamp(cap_m * 1000.0f, 0.0f, 65535.0f));
  }
  return caps;
}

}  // namespace

Result<Tracker> Tracker::create(const TrackerSettings& settings, const DepthIntrinsics& intrinsics,
                                const SensorPose& pose) {
  if (Status s = validate(settings); !s) return s.error();
  if (intrinsics.width_px < 2 || intrinsics.height_px < 2 || intrinsics.width_px > 4096 ||
      intrinsics.height_px > 4096 || !(intrinsics.fx_px > 0) || !(intrinsics.fy_px > 0))
    return make_error("tracking: depth intrinsics " + std::to_string(intrinsics.width_px) + " x " +
                      std::to_string(intrinsics.height_px) + " px: not a camera");
  return Tracker(settings, intrinsics, pose);
}

Tracker::Tracker(const TrackerSettings& s, const DepthIntrinsics& in, const SensorPose& pose)
    : settings_(s),
      intrinsics_(in),
      camera_world_m_(pose.camera_to_world.translation()),
      filter_x_(s.smoothing_min_cutoff_hz, s.smoothing_beta_per_m, s.smoothing_derivative_cutoff_hz),
      filter_z_(s.smoothing_min_cutoff_hz, s.smoothing_beta_per_m, s.smoothing_derivative_cutoff_hz),
      presence_(s.presence_on_s, s.presence_off_s) {
  const std::size_t n = pixel_count(in);
  ray_world_.resize(n);
  const Eigen::Matrix3f r = pose.camera_to_world.linear();
  for (int v = 0; v < in.height_px; ++v)
    for (int u = 0; u < in.width_px; ++u)
      ray_world_[static_cast<std::size_t>(v) * static_cast<std::size_t>(in.width_px) + static_cast<std::size_t>(u)] =
          r * Eigen::Vector3f((static_cast<float>(u) - in.cx_px) / in.fx_px,
                              (static_cast<float>(v) - in.cy_px) / in.fy_px, 1.0f);
  background_.allocate(floor_caps_mm(camera_world_m_, ray_world_, s.min_foreground_height_m), s);
  blobs_.allocate(in.width_px, in.height_px, s.max_blobs);
  mask_.assign(n, 0);
  point_x_m_.assign(n, 0.0f);
  point_z_m_.assign(n, 0.0f);
  point_blob_.assign(n, 0);
  sorted_x_m_.assign(n, 0.0f);
  sorted_z_m_.assign(n, 0.0f);
  const auto max_blobs = static_cast<std::size_t>(s.max_blobs);
  blob_sum_xz_m_.assign(max_blobs, Eigen::Vector2f::Zero());
  blob_points_.assign(max_blobs, 0);
  blob_at_edge_.assign(max_blobs, 0);
  person_of_blob_.assign(max_blobs, -1);
  person_first_.assign(max_blobs, 0);
  person_fill_.assign(max_blobs, 0);
  people_.assign(max_blobs, PersonBlob{});
}

// Foreground: valid, nearer than the background allows, and above the floor (in the limit).
void Tracker::mark_foreground(std::span<const std::uint16_t> depth_mm) {
  for (std::size_t i = 0; i < depth_mm.size(); ++i) {
    const std::uint16_t d = depth_mm[i];
    mask_[i] = static_cast<std::uint8_t>((d != 0) & (d < background_.foreground_below_mm(i)));
  }
}

Eigen::Vector2f Tracker::floor_position(std::size_t first, std::size_t count) {
  Eigen::Vector2f xz(median({sorted_x_m_.data() + first, count}), median({sorted_z_m_.data() + first, count}));
  Eigen::Vector2f away = xz - Eigen::Vector2f(camera_world_m_.x(), camera_world_m_.z());
  if (away.norm() > 1e-3f) xz += settings_.body_half_depth_m * away.normalized();
  return xz;
}

// Every point above min_point_height_m of a kept blob, with its blob, and each blob's mean.
void Tracker::collect_points(std::span<const std::uint16_t> depth_mm, std::size_t blob_count) {
  std::fill_n(blob_sum_xz_m_.begin(), blob_count, Eigen::Vector2f::Zero());
  std::fill_n(blob_points_.begin(), blob_count, 0);
  std::fill_n(blob_at_edge_.begin(), blob_count, 0);
  const auto width = static_cast<std::size_t>(intrinsics_.width_px);
  point_count_ = 0;
  for (std::int32_t p : blobs_.foreground_pixels()) {
    const auto i = static_cast<std::size_t>(p);
    const int k = blobs_.blob_of(i);
    if (k < 0) continue;
    mask_[i] = kPerson;
    const std::size_t u = i % width;
    if (u == 0 || u + 1 == width) blob_at_edge_[static_cast<std::size_t>(k)] = 1;
    const Eigen::Vector3f point = camera_world_m_ + 0.001f * static_cast<float>(depth_mm[i]) * ray_world_[i];
    if (point.y() < settings_.min_point_height_m) continue;
    const auto blob = static_cast<std::size_t>(k);
    blob_sum_xz_m_[blob] += Eigen::Vector2f(point.x(), point.z());
    ++blob_points_[blob];
    point_blob_[point_count_] = static_cast<std::uint8_t>(k);
    point_x_m_[point_count_] = point.x();
    point_z_m_[point_count_++] = point.z();
  }
}

// One person is often several blobs (an arm apart from the body by a depth edge, someone split
// by a nearer person): blobs whose mean floor positions are closer than merge_distance_m join
// the larger one. Fills person_of_blob_; returns the number of people.
std::size_t Tracker::group_blobs(std::size_t blob_count) {
  std::size_t people = 0;
  for (std::size_t k = 0; k < blob_count; ++k) {
    person_of_blob_[k] = -1;
    if (blob_points_[k] == 0) continue;
    const Eigen::Vector2f mean = blob_sum_xz_m_[k] / static_cast<float>(blob_points_[k]);
    blob_sum_xz_m_[k] = mean;
    for (std::size_t j = 0; j < k && person_of_blob_[k] < 0; ++j)
      if (person_of_blob_[j] >= 0 && (blob_sum_xz_m_[j] - mean).norm() < settings_.merge_distance_m)
        person_of_blob_[k] = person_of_blob_[j];
    if (person_of_blob_[k] < 0) person_of_blob_[k] = static_cast<std::int32_t>(people++);
  }
  return people;
}

void Tracker::locate_people(std::span<const std::uint16_t> depth_mm, std::span<const Blob> blobs) {
  collect_points(depth_mm, blobs.size());
  people_count_ = group_blobs(blobs.size());
  for (std::size_t q = 0; q < people_count_; ++q) people_[q] = PersonBlob{};
  std::fill_n(person_fill_.begin(), people_count_, 0);
  for (std::size_t k = 0; k < blobs.size(); ++k) {
    if (person_of_blob_[k] < 0) continue;
    const auto q = static_cast<std::size_t>(person_of_blob_[k]);
    people_[q].pixel_count += blobs[k].pixel_count;
    people_[q].at_image_edge = people_[q].at_image_edge || blob_at_edge_[k] != 0;
    person_fill_[q] += blob_points_[k];
  }
  for (std::size_t q = 0, offset = 0; q < people_count_; ++q) {
    person_first_[q] = offset;
    offset += person_fill_[q];
    person_fill_[q] = 0;
  }
  for (std::size_t n = 0; n < point_count_; ++n) {
    const auto q = static_cast<std::size_t>(person_of_blob_[point_blob_[n]]);
    const std::size_t at = person_first_[q] + person_fill_[q]++;
    sorted_x_m_[at] = point_x_m_[n];
    sorted_z_m_[at] = point_z_m_[n];
  }
  for (std::size_t q = 0; q < people_count_; ++q) {
    PersonBlob& person = people_[q];
    person.floor_xz_m = floor_position(person_first_[q], person_fill_[q]);
    person.in_zone = settings_.zone.contains(person.floor_xz_m.x(), person.floor_xz_m.y());
  }
}

// The visitor: in the zone and nearest the board; smoothed, and restarted on a jump.
void Tracker::follow_visitor(std::int64_t timestamp_ns) {
  const PersonBlob* visitor = nullptr;
  for (std::size_t k = 0; k < people_count_; ++k)
    if (people_[k].in_zone && (!visitor || people_[k].floor_xz_m.y() < visitor->floor_xz_m.y())) visitor = &people_[k];
  VisitorEstimate& e = estimate_;
  e.seen = visitor != nullptr;
  e.people_seen = static_cast<int>(people_count_);
  e.blob_pixels = visitor ? visitor->pixel_count : 0;
  e.at_image_edge = visitor && visitor->at_image_edge;
  if (visitor) {
    const Eigen::Vector2f raw = visitor->floor_xz_m;
    const Eigen::Vector2f last(e.position_world_m.x(), e.position_world_m.z());
    if (!was_seen_ || (raw - last).norm() > settings_.switch_distance_m) {
      filter_x_.reset();
      filter_z_.reset();
    }
    const float dt_s = static_cast<float>(timestamp_ns - last_timestamp_ns_) * 1e-9f;
    e.raw_position_world_m = Eigen::Vector3f(raw.x(), 0.0f, raw.y());
    e.position_world_m = Eigen::Vector3f(filter_x_.update(raw.x(), dt_s), 0.0f, filter_z_.update(raw.y(), dt_s));
  }
  was_seen_ = e.seen;
  e.present = presence_.update(e.seen, timestamp_ns);
}

const VisitorEstimate& Tracker::update(const DepthImageView& frame) {
  estimate_.timestamp_ns = frame.timestamp_ns;
  const bool fits =
      frame.depth_mm.size() == pixel_count(intrinsics_) && frame.intrinsics.width_px == intrinsics_.width_px;
  if (!fits) ++rejected_frames_;
  if (fits && !background_.ready()) {
    background_.learn(frame.depth_mm);
  } else if (fits) {
    mark_foreground(frame.depth_mm);
    const auto blobs =
        blobs_.find(mask_, frame.depth_mm, static_cast<int>(settings_.neighbour_jump_mm), settings_.min_blob_pixels);
    locate_people(frame.depth_mm, blobs);
    background_.update(intrinsics_.width_px, frame.depth_mm, mask_, kPerson);
  } else {
    people_count_ = 0;
  }
  estimate_.background_ready = background_.ready();
  if (estimate_.background_ready || !fits) follow_visitor(frame.timestamp_ns);
  last_timestamp_ns_ = frame.timestamp_ns;
  return estimate_;
}

}  // namespace kiosk::tracking
