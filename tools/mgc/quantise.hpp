// Packing joint rotations into QFRM (smallest-three with per-joint ranges, motion_format.hpp).
//
// Bit widths follow each joint's lever arm: a rotation error of e radians at joint j moves the
// points below it by up to e * lever_j, so the step of joint j is tolerance / lever_j, and a
// component that hardly moves over the data gets few bits. The tolerance is searched so that
// the measured fingertip error (decode every frame, FK, compare with the float pose) stays
// under the target: the report's max_fingertip_quantisation_error_mm is measured, not bounded.
#pragma once

#include <cstdint>
#include <vector>

#include "mgc/motion_set.hpp"
#include "motion/motion_format.hpp"

namespace kiosk::mgc {

struct QuantiseOptions {
  double max_fingertip_error_m = 0.001;  // target; the limit is 2 mm
  double min_lever_m = 0.1;              // leaf joints still get this lever (they are drawn)
};

struct PackedFrames {
  std::vector<motion::JointQuant> joints;
  std::vector<std::uint8_t> bytes;  // frame_count * stride + kFramePaddingBytes
  std::uint32_t frame_bits = 0;
  std::uint32_t stride_bytes = 0;
  double tolerance_m = 0;            // the lever tolerance that was chosen
  double max_fingertip_error_m = 0;  // measured over every frame
  double max_joint_error_m = 0;      // measured over every frame and joint
};

// Longest rest-offset path from each joint to a descendant (metres).
std::vector<double> lever_arms_m(const Skeleton& skeleton);

// Packs with a given tolerance (no search); errors measured.
PackedFrames pack_frames(const MotionSet& set, double tolerance_m, const QuantiseOptions& options);

// Searches the tolerance for the smallest blob within options.max_fingertip_error_m.
PackedFrames quantise(const MotionSet& set, const QuantiseOptions& options);

}  // namespace kiosk::mgc
