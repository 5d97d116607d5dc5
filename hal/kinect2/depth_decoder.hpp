// Decoding a raw frame to millimetres (§3.3-§3.4), on the depth worker thread: unpack the
// nine phase images, form one phasor per frequency with the device's P0 offsets, reject weak
// pixels by amplitude, unwrap the three frequencies (80/16/120 MHz) to one range, reject pixels
// whose frequencies disagree (a threshold that tightens with amplitude), convert the ray range
// to depth along the optical axis with the emitter-offset correction, clip to the valid range.
// Optional: a joint bilateral filter of the phasors (3x3) and an edge-aware filter of the
// depth that removes flying pixels at object edges. create() computes every per-pixel table
// (P0 phasors, rays, emitter terms); decode() allocates nothing and works row by row in plain
// float loops without branches that the compiler vectorises (the code-table lookups and the
// confidence threshold's table are the only scalar passes).
//
// Row conventions: output row y (0 = top) reads stored row stored_row(y); the device's P0
// table row y is used for output row y (libfreenect2 flips the tables and flips its output,
// which cancels); the ray of pixel (x, y) comes from the intrinsics at (x + 0.5, y + 0.5).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "hal/kinect2/command_codec.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "tracking/depth_image.hpp"

namespace kiosk::hal::kinect2 {

struct DecoderSettings {
  bool bilateral_filter = false;
  bool edge_filter = false;
  float min_depth_mm = 500.0f;
  float max_depth_mm = 4500.0f;
  float individual_amplitude_min = 3.0f;  // every frequency's amplitude at least this
  float total_amplitude_min = 10.0f;      // and their sum
  // Unwrapping confidence: frequencies may disagree by this phase (rad); the threshold runs from
  // max (weak returns) to min (strong ones) as amplitude grows.
  float min_disagreement_rad = 0.3490659f;
  float max_disagreement_rad = 0.6108653f;
  // Edge-aware filter.
  float edge_amplitude_floor = 50.0f;      // amplitude mean floored here for the variation test
  float edge_amplitude_variation = 0.05f;  // sigma / mean at least this: a candidate edge
  float edge_near_jump_mm = 50.0f;         // a neighbour this much nearer ...
  float edge_far_jump_mm = 30.0f;          // ... and one this much farther: a flying pixel
  float edge_span_mm = 100.0f;             // or neighbours spanning this much: an edge
  int edge_max_invalid_neighbours = 5;     // more invalid neighbours: an isolated pixel
};

// Pixel rays from the IR intrinsics with the Brown distortion inverted (Newton, double).
struct UndistortedRays {
  std::vector<float> xu, yu;  // per pixel, normalised image coordinates
};
UndistortedRays undistort_pixels(const DepthCameraParams& params);
// The Brown model forward (for tests): undistorted -> distorted normalised coordinates.
void distort(const DepthCameraParams& params, double xu, double yu, double& xd, double& yd);

struct DecodeStats {
  std::size_t valid_pixels = 0;
};

// The frequencies' allowed disagreement (rad) for the strongest amplitude A:
// clamp(exp(slope ln A + offset log2 10), lo, hi), tabulated per integer amplitude (constant
// outside ~300..900).
struct DisagreementThreshold {
  std::array<float, 1024> value{};
  DisagreementThreshold() = default;
  DisagreementThreshold(float lo, float hi);
  float operator()(float amp) const { return value[static_cast<std::size_t>(std::min(amp, 1023.0f))]; }
};

class DepthDecoder {
 public:
  static Result<DepthDecoder> create(const DeviceTables& tables, const DecoderSettings& settings);

  // depth_mm: kPixels values, row-major, 0 = no reading.
  DecodeStats decode(const RawFrame& frame, std::span<std::uint16_t> depth_mm);
  tracking::DepthIntrinsics intrinsics() const { return intrinsics_; }
  const DecoderSettings& settings() const { return settings_; }

 private:
  DepthDecoder() = default;
  void unpack_row(const RawFrame& frame, int y, float* m) const;
  void phasors_row(const float* m, std::size_t pixel0, float* a, float* b, float* amp, std::size_t stride) const;
  void depth_row(const float* a, const float* b, const float* amp, std::size_t stride, std::size_t pixel0,
                 const float* edge_flag);
  void bilateral();
  void edge_filter();
  DecodeStats finish(std::span<std::uint16_t> depth_mm) const;

  DecoderSettings settings_;
  tracking::DepthIntrinsics intrinsics_;
  std::array<float, 2048> code_value_{};
  // e^{-i p0'} per frequency, scaled by the frequency's amplitude factor: [k * kPixels + i].
  std::vector<float> p0_cos_, p0_sin_;
  std::vector<float> ray_scale_;        // sqrt(xu^2 + yu^2 + 1)
  std::vector<float> emitter_term_mm_;  // 22.5 * xu: the 45 mm emitter-lens baseline
  // Phasor planes (a, b, amplitude) for 3 frequencies, and their filtered copy (bilateral only).
  std::vector<float> a_, b_, amp_, fa_, fb_;
  std::vector<float> edge_flag_;  // 1: bilateral's max-edge test failed
  std::vector<float> depth_f_, amp_mean_, depth_in_, unit_a_, unit_b_;
  // One row's scratch: the nine measurements [s * kWidth + x], its phasors [k * kWidth + x],
  // the unwrapping's per-pixel results.
  std::vector<float> row_m_, row_a_, row_b_, row_amp_;
  std::vector<float> row_z_, row_disagreement_, row_amax_;
  DisagreementThreshold threshold_;
};

}  // namespace kiosk::hal::kinect2
