#include "tracking/tracker_settings.hpp"

namespace kiosk::tracking {
namespace {

Error bad(const char* key, const char* what) { return make_error(std::string("tracking.") + key + ": " + what); }

}  // namespace

Status validate(const TrackerSettings& s) {
  if (s.min_blob_pixels < 1) return bad("min_blob_pixels", "must be >= 1");
  if (!(s.presence_on_s >= 0)) return bad("presence_on_s", "must be >= 0");
  if (!(s.presence_off_s >= 0)) return bad("presence_off_s", "must be >= 0");
  if (!(s.zone.x_min_m < s.zone.x_max_m) || !(s.zone.z_min_m < s.zone.z_max_m))
    return bad("interaction_zone_m", "needs x_min < x_max and z_min < z_max");
  if (s.background_learn_frames < 1 || s.background_learn_frames > 60000)
    return bad("background_learn_frames", "must be in [1, 60000]");
  if (!(s.background_update_share >= 0 && s.background_update_share <= 1))
    return bad("background_update_share", "must be in [0, 1]");
  if (!(s.background_reveal_share >= 0 && s.background_reveal_share <= 1))
    return bad("background_reveal_share", "must be in [0, 1]");
  if (!(s.foreground_min_mm > 0)) return bad("foreground_min_mm", "must be > 0");
  if (!(s.neighbour_jump_mm > 0)) return bad("neighbour_jump_mm", "must be > 0");
  if (!(s.merge_distance_m >= 0)) return bad("merge_distance_m", "must be >= 0");
  if (s.max_blobs < 1 || s.max_blobs > 256) return bad("max_blobs", "must be in [1, 256]");
  if (!(s.smoothing_min_cutoff_hz > 0) || !(s.smoothing_derivative_cutoff_hz > 0) || !(s.smoothing_beta_per_m >= 0))
    return bad("smoothing", "cutoffs must be > 0 and beta >= 0");
  return {};
}

}  // namespace kiosk::tracking
