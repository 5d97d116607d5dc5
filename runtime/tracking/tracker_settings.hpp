// What the tracker is told: the board config's [tracking] keys (min_blob_pixels,
// presence_on_s, presence_off_s, interaction_zone_m) and the tuning below them, with defaults
// that work for a Kinect v2 over the wall (board/sim/board.toml).
#pragma once

#include <cstdint>
#include <string>

#include "core/result.hpp"

namespace kiosk::tracking {

// Where a visitor stands to use the board: world floor metres (x along the wall, z out of it).
struct InteractionZone {
  float x_min_m = -0.8f;
  float x_max_m = 2.0f;
  float z_min_m = 0.3f;
  float z_max_m = 2.5f;
  bool contains(float x_m, float z_m) const {
    return x_m >= x_min_m && x_m <= x_max_m && z_m >= z_min_m && z_m <= z_max_m;
  }
};

struct TrackerSettings {
  // Board config.
  int min_blob_pixels = 400;    // a person is at least this many foreground pixels
  double presence_on_s = 0.5;   // seen in the zone this long: present
  double presence_off_s = 1.5;  // unseen this long: absent
  InteractionZone zone;

  // Background model.
  int background_learn_frames = 15;       // the first frames (an empty room) make the background
  float background_update_share = 0.01f;  // per frame, toward the reading, where nobody is
  float background_reveal_share = 0.1f;   // faster where the reading is farther (something left)
  float foreground_min_mm = 60.0f;        // nearer than the background by this + the term below
  float foreground_per_m2_mm = 10.0f;     // ... x depth_m^2 (the sensor's noise grows so)
  float min_foreground_height_m = 0.1f;   // lower points are floor (noise, feet): not foreground

  // Blobs and their floor position.
  float neighbour_jump_mm = 100.0f;  // neighbours further apart in depth are different blobs
  float min_point_height_m = 0.3f;   // only points above this make the floor position
  float body_half_depth_m = 0.065f;  // the camera sees the front: the body axis is this behind
  int max_blobs = 16;                // the largest ones are kept
  float merge_distance_m = 0.35f;    // blobs whose mean floor positions are closer are one person

  // Smoothing (one-euro filter, Casiez et al. 2012) and target switches.
  float smoothing_min_cutoff_hz = 1.0f;
  float smoothing_beta_per_m = 8.0f;  // cutoff grows by this x speed (m/s): little lag walking
  float smoothing_derivative_cutoff_hz = 1.0f;
  float switch_distance_m = 0.5f;  // a jump this large is another person: restart the filter
};

// An error naming the first bad setting ("tracking.presence_on_s: must be >= 0"), or ok.
Status validate(const TrackerSettings& settings);

}  // namespace kiosk::tracking
