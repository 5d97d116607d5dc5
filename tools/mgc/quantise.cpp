// Rotation packing: ranges, bit widths, the bit writer, the measured error and the search.
#include "mgc/quantise.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "motion/rotation_codec.hpp"

namespace kiosk::mgc {

namespace {

using motion::JointQuant;

// Smallest-three: index of the largest |component| (coeffs order x, y, z, w), the quaternion
// flipped so it is positive, and the other three in index order.
struct Split {
  int index;
  std::array<float, 3> rest;
};

Split split(const Eigen::Quaternionf& q) {
  Eigen::Vector4f c = q.normalized().coeffs();
  int index = 0;
  for (int i = 1; i < 4; ++i)
    if (std::fabs(c[i]) > std::fabs(c[index])) index = i;
  if (c[index] < 0) c = -c;
  Split s{index, {}};
  for (int i = 0, slot = 0; i < 4; ++i)
    if (i != index) s.rest[static_cast<std::size_t>(slot++)] = c[i];
  return s;
}

struct Ranges {
  float lo[4][3], hi[4][3];
  bool used[4] = {false, false, false, false};
};

std::vector<Ranges> joint_ranges(const MotionSet& set) {
  const auto joints = static_cast<std::size_t>(set.joint_count());
  std::vector<Ranges> r(joints);
  for (auto& x : r)
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) x.lo[k][c] = 1, x.hi[k][c] = -1;
  for (std::size_t f = 0; f < set.frame_count(); ++f)
    for (std::size_t j = 0; j < joints; ++j) {
      const Split s = split(set.local_rotations[f * joints + j]);
      Ranges& x = r[j];
      x.used[s.index] = true;
      for (int c = 0; c < 3; ++c) {
        x.lo[s.index][c] = std::min(x.lo[s.index][c], s.rest[static_cast<std::size_t>(c)]);
        x.hi[s.index][c] = std::max(x.hi[s.index][c], s.rest[static_cast<std::size_t>(c)]);
      }
    }
  return r;
}

JointQuant joint_layout(const Ranges& r, double step_target) {
  JointQuant q{};
  int used = 0;
  for (int k = 0; k < 4; ++k)
    if (r.used[k]) ++used, q.fixed_index = static_cast<std::uint8_t>(k);
  q.index_bits = used > 1 ? 2 : 0;
  for (int c = 0; c < 3; ++c) {
    double range = 0;
    for (int k = 0; k < 4; ++k)
      if (r.used[k]) range = std::max(range, double(r.hi[k][c]) - r.lo[k][c]);
    const double levels = range / step_target;
    int bits = levels <= 0.5 ? 0 : static_cast<int>(std::ceil(std::log2(levels + 1.0)));
    q.component_bits[c] = static_cast<std::uint8_t>(std::clamp(bits, 0, int(motion::kMaxComponentBits)));
  }
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) {
      if (!r.used[k]) {
        q.lo[k][c] = 0, q.step[k][c] = 0;
        continue;
      }
      const double range = double(r.hi[k][c]) - r.lo[k][c];
      const std::uint32_t max_q = (1u << q.component_bits[c]) - 1;
      if (max_q == 0) {  // constant: the midpoint halves the error
        q.lo[k][c] = static_cast<float>(r.lo[k][c] + range / 2);
        q.step[k][c] = 0;
      } else {
        q.lo[k][c] = r.lo[k][c];
        q.step[k][c] = static_cast<float>(range / max_q);
      }
    }
  return q;
}

void write_bits(std::vector<std::uint8_t>& out, std::uint64_t position, std::uint32_t value, unsigned bits) {
  for (unsigned b = 0; b < bits; ++b, ++position)
    if (value >> b & 1u) out[position / 8] |= static_cast<std::uint8_t>(1u << (position % 8));
}

std::uint32_t quantise_value(float v, float lo, float step, unsigned bits) {
  if (bits == 0 || step <= 0) return 0;
  const double q = std::round((double(v) - lo) / step);
  return static_cast<std::uint32_t>(std::clamp(q, 0.0, double((1u << bits) - 1)));
}

void encode(const MotionSet& set, PackedFrames& p) {
  const auto joints = static_cast<std::size_t>(set.joint_count());
  p.bytes.assign(std::size_t{set.frame_count()} * p.stride_bytes + motion::kFramePaddingBytes, 0);
  for (std::size_t f = 0; f < set.frame_count(); ++f) {
    const std::uint64_t base = f * p.stride_bytes * 8;
    for (std::size_t j = 0; j < joints; ++j) {
      const JointQuant& q = p.joints[j];
      const Split s = split(set.local_rotations[f * joints + j]);
      std::uint64_t pos = base + q.bit_offset;
      if (q.index_bits) write_bits(p.bytes, pos, static_cast<std::uint32_t>(s.index), 2), pos += 2;
      for (int c = 0; c < 3; ++c) {
        const unsigned bits = q.component_bits[c];
        write_bits(p.bytes, pos,
                   quantise_value(s.rest[static_cast<std::size_t>(c)], q.lo[s.index][c], q.step[s.index][c], bits),
                   bits);
        pos += bits;
      }
    }
  }
}

void measure(const MotionSet& set, PackedFrames& p) {
  const auto joints = static_cast<std::size_t>(set.joint_count());
  std::vector<Eigen::Quaternionf> decoded(joints), rot_a(joints), rot_b(joints);
  std::vector<Eigen::Vector3f> pos_a(joints), pos_b(joints);
  p.max_fingertip_error_m = p.max_joint_error_m = 0;
  const auto tip = static_cast<std::size_t>(set.fingertip_joint);
  for (std::uint32_t f = 0; f < set.frame_count(); ++f) {
    motion::decode_frame_rotations(p.joints, p.bytes.data(), p.stride_bytes, f, decoded);
    local_to_model(set.skeleton, set.pose(f), pos_a, rot_a);
    local_to_model(set.skeleton, PoseView{set.root_world_m[f], decoded}, pos_b, rot_b);
    for (std::size_t j = 0; j < joints; ++j) {
      const double e = (pos_a[j] - pos_b[j]).norm();
      p.max_joint_error_m = std::max(p.max_joint_error_m, e);
      if (j == tip) p.max_fingertip_error_m = std::max(p.max_fingertip_error_m, e);
    }
  }
}

}  // namespace

std::vector<double> lever_arms_m(const Skeleton& s) {
  std::vector<double> lever(static_cast<std::size_t>(s.joint_count()), 0.0);
  for (int i = s.joint_count() - 1; i > 0; --i) {  // children after parents: one backward pass
    const auto p = static_cast<std::size_t>(s.parents[static_cast<std::size_t>(i)]);
    lever[p] =
        std::max(lever[p], lever[static_cast<std::size_t>(i)] + s.rest_offsets[static_cast<std::size_t>(i)].norm());
  }
  return lever;
}

PackedFrames pack_frames(const MotionSet& set, double tolerance_m, const QuantiseOptions& options) {
  const std::vector<Ranges> ranges = joint_ranges(set);
  const std::vector<double> lever = lever_arms_m(set.skeleton);
  PackedFrames p;
  p.tolerance_m = tolerance_m;
  std::uint32_t bit = 0;
  for (std::size_t j = 0; j < ranges.size(); ++j) {
    // An angle error of ~2 * (component error) radians; half a step of error per component.
    const double arm = set.skeleton.is_end_site[j] ? 0.0 : std::max(lever[j], options.min_lever_m);
    const double step = arm > 0 ? tolerance_m / arm : 1e9;
    JointQuant q = joint_layout(ranges[j], step);
    q.bit_offset = bit;
    bit += q.index_bits + q.component_bits[0] + q.component_bits[1] + q.component_bits[2];
    p.joints.push_back(q);
  }
  p.frame_bits = bit;
  p.stride_bytes = (bit + 7) / 8;
  encode(set, p);
  measure(set, p);
  return p;
}

PackedFrames quantise(const MotionSet& set, const QuantiseOptions& options) {
  const double target = options.max_fingertip_error_m;
  // Grow the tolerance while the measured error stays under the target; shrink when over.
  double tol = target / 4;
  PackedFrames best = pack_frames(set, tol, options);
  while (best.max_fingertip_error_m > target && tol > 1e-7) best = pack_frames(set, tol /= 2, options);
  for (int step = 0; step < 12; ++step) {
    PackedFrames next = pack_frames(set, tol * 1.25, options);
    if (next.max_fingertip_error_m > target) break;
    tol *= 1.25;
    best = std::move(next);
  }
  return best;
}

}  // namespace kiosk::mgc
