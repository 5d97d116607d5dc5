#include "hal/kinect2/depth_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>

#include "hal/kinect2/pixel_layout.hpp"

namespace kiosk::hal::kinect2 {

static_assert(std::endian::native == std::endian::little, "the unpacker reads LE words directly");

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr float kP0Scale = 0.000031f * std::numbers::pi_v<float>;            // p0' = -P0 * kP0Scale rad
constexpr std::array<float, 3> kWavelengthMm = {1875.0f, 9375.0f, 1250.0f};  // c / (2 f)
constexpr float kInvWavelength1 = 1.0f / 9375.0f;
constexpr float kInvWavelength2 = 1.0f / 1250.0f;
constexpr float kPeriod02Mm = 3750.0f;  // common period of 80 and 120 MHz
constexpr std::array<float, 3> kAmplitudePerFrequency = {1.322581f, 1.0f, 1.612903f};
constexpr float kAmplitudeScale = 0.6666667f;
constexpr float kSin120 = 0.8660254f;
constexpr float kEmitterBaselineTerm = 22.5f;  // mm: z = r^2 / (r s - 22.5 xu)

// atan2 with |error| < 1e-5 rad: a polynomial for atan on [0, 1] and octant reflection.
inline float fast_atan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  const float z = mn / std::max(mx, 1e-30f);
  const float s = z * z;
  float r = z * (0.99997726f +
                 s * (-0.33262347f + s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f + s * -0.01172120f)))));
  r = ay > ax ? 1.5707963f - r : r;  // selects, not branches: the row loop vectorises
  r = x < 0.0f ? 3.1415927f - r : r;
  return y < 0.0f ? -r : r;
}

inline float cycles(float b, float a) {
  float t = fast_atan2(b, a) * (1.0f / kTwoPi);
  return t < 0.0f ? t + 1.0f : t;
}

// Round to nearest without a libm call (nearbyint is one on baseline x86-64); |v| < 2^30.
inline float round_near(float v) { return static_cast<float>(static_cast<int>(v + (v >= 0.0f ? 0.5f : -0.5f))); }

inline float wrap_half(float v) { return v - round_near(v); }

// exp(-x) for x >= 0 as (1 - x/64)^64 (0 beyond 64): within ~40 % at x = 7 where the weight is
// already < 0.002, exact at 0; a filter weight needs no more, and it vectorises.
inline float fast_exp_neg(float x) {
  float v = std::max(0.0f, 1.0f - x * (1.0f / 64.0f));
  v *= v;
  v *= v;
  v *= v;
  v *= v;
  v *= v;
  v *= v;
  return v;
}

}  // namespace

void distort(const DepthCameraParams& p, double xu, double yu, double& xd, double& yd) {
  const double r2 = xu * xu + yu * yu;
  const double radial = 1.0 + r2 * (p.k1 + r2 * (p.k2 + r2 * p.k3));
  xd = xu * radial + 2.0 * p.p1 * xu * yu + p.p2 * (r2 + 2.0 * xu * xu);
  yd = yu * radial + p.p1 * (r2 + 2.0 * yu * yu) + 2.0 * p.p2 * xu * yu;
}

namespace {

// Newton on f(u) = distort(u) - d with a numeric Jacobian; converges in a few steps for the
// Kinect's mild distortion.
void undistort_point(const DepthCameraParams& p, double xd, double yd, double& xu, double& yu) {
  xu = xd;
  yu = yd;
  for (int it = 0; it < 100; ++it) {
    double fx, fy;
    distort(p, xu, yu, fx, fy);
    const double ex = fx - xd, ey = fy - yd;
    if (ex * ex + ey * ey < 1e-24) break;
    constexpr double h = 1e-7;
    double ax, ay, bx, by;
    distort(p, xu + h, yu, ax, ay);
    distort(p, xu, yu + h, bx, by);
    const double j11 = (ax - fx) / h, j21 = (ay - fy) / h, j12 = (bx - fx) / h, j22 = (by - fy) / h;
    const double det = j11 * j22 - j12 * j21;
    if (std::fabs(det) < 1e-12) break;
    xu -= (j22 * ex - j12 * ey) / det;
    yu -= (-j21 * ex + j11 * ey) / det;
  }
}

}  // namespace

UndistortedRays undistort_pixels(const DepthCameraParams& p) {
  UndistortedRays rays;
  rays.xu.resize(kPixels);
  rays.yu.resize(kPixels);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      double xu, yu;
      undistort_point(p, (x + 0.5 - p.cx) / p.fx, (y + 0.5 - p.cy) / p.fy, xu, yu);
      const std::size_t i = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      rays.xu[i] = static_cast<float>(xu);
      rays.yu[i] = static_cast<float>(yu);
    }
  return rays;
}

Result<DepthDecoder> DepthDecoder::create(const DeviceTables& tables, const DecoderSettings& settings) {
  for (const auto& t : tables.p0.table)
    if (t.size() != kPixels) return make_error("kinect2 decoder: P0 tables of the wrong size");
  if (!(settings.min_depth_mm >= 0 && settings.max_depth_mm > settings.min_depth_mm))
    return make_error("kinect2 decoder: depth range must be 0 <= min < max");
  DepthDecoder d;
  d.settings_ = settings;
  const DepthCameraParams& p = tables.params;
  d.intrinsics_ = {kWidth, kHeight, p.fx, p.fy, p.cx, p.cy};
  d.code_value_ = make_code_table();
  for (int x = 0; x < kWidth; ++x) {
    const int bit = 11 * packed_slot(x);
    d.column_word_[static_cast<std::size_t>(x)] = static_cast<std::uint16_t>(bit >> 4);
    d.column_shift_[static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(bit & 15);
  }
  d.p0_cos_.resize(3 * kPixels);
  d.p0_sin_.resize(3 * kPixels);
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < kPixels; ++i) {
      const double p0 = -static_cast<double>(tables.p0.table[k][i]) * kP0Scale;
      d.p0_cos_[k * kPixels + i] = static_cast<float>(std::cos(p0));
      d.p0_sin_[k * kPixels + i] = static_cast<float>(std::sin(p0));
    }
  const UndistortedRays rays = undistort_pixels(p);
  d.ray_scale_.resize(kPixels);
  d.emitter_term_mm_.resize(kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) {
    d.ray_scale_[i] = std::sqrt(rays.xu[i] * rays.xu[i] + rays.yu[i] * rays.yu[i] + 1.0f);
    d.emitter_term_mm_[i] = kEmitterBaselineTerm * rays.xu[i];
  }
  d.a_.resize(3 * kPixels);
  d.b_.resize(3 * kPixels);
  d.amp_.resize(3 * kPixels);
  d.fa_.resize(3 * kPixels);
  d.fb_.resize(3 * kPixels);
  d.edge_flag_.resize(kPixels);
  d.depth_f_.resize(kPixels);
  d.amp_mean_.resize(kPixels);
  d.depth_in_.resize(kPixels);
  d.unit_a_.resize(kPixels);
  d.unit_b_.resize(kPixels);
  d.row_a_.resize(3 * kWidth);
  d.row_b_.resize(3 * kWidth);
  d.row_amp_.resize(3 * kWidth);
  d.threshold_ = DisagreementThreshold(settings.min_disagreement_rad, settings.max_disagreement_rad);
  return d;
}

// Phasor of each frequency for row y: a + ib = e^{-i p0'} * sum_j m_j e^{-i theta_j}, scaled
// by the frequency's amplitude factor; amplitude < 0 marks a saturated measurement.
void DepthDecoder::phasors_row(const RawFrame& frame, int y, float* a, float* b, float* amp) const {
  const std::size_t row_offset = static_cast<std::size_t>(stored_row(y)) * kRowBytes;
  const std::size_t pixel0 = static_cast<std::size_t>(y) * kWidth;
  for (int k = 0; k < 3; ++k) {
    const std::uint8_t* rows[3];
    for (int j = 0; j < 3; ++j)
      rows[j] = frame.bytes.data() + static_cast<std::size_t>(sub_image_of(k, j)) * kSubImageBytes + row_offset;
    const float* pc = p0_cos_.data() + static_cast<std::size_t>(k) * kPixels + pixel0;
    const float* ps = p0_sin_.data() + static_cast<std::size_t>(k) * kPixels + pixel0;
    const float scale = kAmplitudePerFrequency[static_cast<std::size_t>(k)];
    float* ak = a + static_cast<std::size_t>(k) * kWidth;  // row buffers: [k * kWidth + x]
    float* bk = b + static_cast<std::size_t>(k) * kWidth;
    float* mk = amp + static_cast<std::size_t>(k) * kWidth;
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t byte = 2u * column_word_[static_cast<std::size_t>(x)];
      const unsigned shift = column_shift_[static_cast<std::size_t>(x)];
      float m[3];
      bool saturated = false;
      for (int j = 0; j < 3; ++j) {
        std::uint32_t word;
        std::memcpy(&word, rows[j] + byte, 4);
        const std::uint32_t code = (word >> shift) & 0x7FF;
        saturated |= code == kSaturatedCode;
        m[j] = code_value_[code];
      }
      const float a0 = m[0] - 0.5f * (m[1] + m[2]);
      const float b0 = kSin120 * (m[2] - m[1]);
      const float ar = (a0 * pc[x] + b0 * ps[x]) * scale;
      const float br = (b0 * pc[x] - a0 * ps[x]) * scale;
      ak[x] = ar;
      bk[x] = br;
      mk[x] = saturated ? -1.0f : std::sqrt(ar * ar + br * br) * kAmplitudeScale;
    }
  }
}

// Depth (mm along the optical axis, unclipped; 0 = rejected) of one pixel from its three
// frequencies' phasors and amplitudes; s = |ray| for z = 1, e = the emitter term (mm).
float DepthDecoder::depth_of(const float* a, const float* b, const float* amp, float s, float e) const {
  if (amp[0] < settings_.individual_amplitude_min || amp[1] < settings_.individual_amplitude_min ||
      amp[2] < settings_.individual_amplitude_min || amp[0] + amp[1] + amp[2] < settings_.total_amplitude_min)
    return 0.0f;  // also saturated pixels (amplitude -1)
  const float t0 = cycles(b[0], a[0]), t1 = cycles(b[1], a[1]), t2 = cycles(b[2], a[2]);
  // 80 and 120 MHz agree every 3.75 m: two 80 MHz wraps to try, the nearest 120 MHz wrap each.
  float r0 = kWavelengthMm[0] * t0;
  float r2 = kWavelengthMm[2] * (round_near(r0 * kInvWavelength2 - t2) + t2);
  const float r0b = kWavelengthMm[0] * (1.0f + t0);
  const float r2b = kWavelengthMm[2] * (round_near(r0b * kInvWavelength2 - t2) + t2);
  if (std::fabs(r0b - r2b) < std::fabs(r0 - r2)) {
    r0 = r0b;
    r2 = r2b;
  }
  const float w0 = amp[0] * amp[0] / (kWavelengthMm[0] * kWavelengthMm[0]);
  const float w1 = amp[1] * amp[1] / (kWavelengthMm[1] * kWavelengthMm[1]);
  const float w2 = amp[2] * amp[2] / (kWavelengthMm[2] * kWavelengthMm[2]);
  float r02 = (w0 * r0 + w2 * r2) / (w0 + w2);
  if (r02 < 0.0f) r02 += kPeriod02Mm;
  // 16 MHz picks which 3.75 m period (of five in its 18.75 m): r02 + 3750 n must match its
  // phase. 3750 n mod 9375 steps through multiples j of 1875 as n = 3 j mod 5.
  const float q = round_near((kWavelengthMm[1] * t1 - r02) * (1.0f / 1875.0f));
  const int j = ((static_cast<int>(q) % 5) + 5) % 5;
  const int n = (3 * j) % 5;
  const float best_r = r02 + kPeriod02Mm * static_cast<float>(n);
  const float best_d1 = wrap_half(best_r * kInvWavelength1 - t1);
  const float allowed = threshold_(std::max(amp[0], std::max(amp[1], amp[2])));
  if (kTwoPi * std::fabs(r0 - r2) / kWavelengthMm[0] > allowed || kTwoPi * std::fabs(best_d1) > allowed) return 0.0f;
  const float r = best_r - best_d1 * kWavelengthMm[1] * w1 / (w0 + w1 + w2);
  const float denominator = r * s - e;
  if (r <= 0.0f || denominator <= 0.0f) return 0.0f;
  return r * r / denominator;
}

// depth_of for a whole row, written without branches so that the compiler vectorises it:
// a, b, amp hold the three frequencies at k * stride + x.
void DepthDecoder::depth_row(const float* a, const float* b, const float* amp, std::size_t stride, const float* s,
                             const float* e, float* z_out, float* amp_mean_out) const {
  const float amp_min = settings_.individual_amplitude_min, total_min = settings_.total_amplitude_min;
  const float thr_lo = settings_.min_disagreement_rad, thr_hi = settings_.max_disagreement_rad;
  for (std::size_t x = 0; x < static_cast<std::size_t>(kWidth); ++x) {
    const float m0 = amp[x], m1 = amp[stride + x], m2 = amp[2 * stride + x];
    const float t0 = cycles(b[x], a[x]), t1 = cycles(b[stride + x], a[stride + x]),
                t2 = cycles(b[2 * stride + x], a[2 * stride + x]);
    const float r0a = kWavelengthMm[0] * t0;
    const float r2a = kWavelengthMm[2] * (round_near(r0a * kInvWavelength2 - t2) + t2);
    const float r0b = r0a + kWavelengthMm[0];
    const float r2b = kWavelengthMm[2] * (round_near(r0b * kInvWavelength2 - t2) + t2);
    const bool second = std::fabs(r0b - r2b) < std::fabs(r0a - r2a);
    const float r0 = second ? r0b : r0a, r2 = second ? r2b : r2a;
    const float w0 = m0 * m0 * (1.0f / (1875.0f * 1875.0f)), w1 = m1 * m1 * (1.0f / (9375.0f * 9375.0f));
    const float w2 = m2 * m2 * (1.0f / (1250.0f * 1250.0f));
    float r02 = (w0 * r0 + w2 * r2) / (w0 + w2 + 1e-30f);
    r02 = r02 < 0.0f ? r02 + kPeriod02Mm : r02;
    const float q = round_near((kWavelengthMm[1] * t1 - r02) * (1.0f / 1875.0f));
    // j = q mod 5 and n = 3 j mod 5 in float arithmetic (exact on these small integers).
    const float qf = q + 5000.0f;
    const float j = qf - 5.0f * static_cast<float>(static_cast<int>(qf * 0.2f + 0.01f));
    const float n = 3.0f * j - 5.0f * static_cast<float>(static_cast<int>(3.0f * j * 0.2f + 0.01f));
    const float r_best = r02 + kPeriod02Mm * n;
    const float d1 = wrap_half(r_best * kInvWavelength1 - t1);
    const float amax = std::max(m0, std::max(m1, m2));
    // The disagreement threshold, linear between its clamps (A ~305 -> 0.611, A ~871 -> 0.349).
    const float allowed =
        std::min(thr_hi, std::max(thr_lo, thr_hi + (amax - 305.0f) * ((thr_lo - thr_hi) / (871.0f - 305.0f))));
    const float r = r_best - d1 * kWavelengthMm[1] * w1 / (w0 + w1 + w2 + 1e-30f);
    const float denominator = r * s[x] - e[x];
    const bool valid = (m0 >= amp_min) & (m1 >= amp_min) & (m2 >= amp_min) & (m0 + m1 + m2 >= total_min) &
                       (kTwoPi * std::fabs(r0 - r2) * (1.0f / 1875.0f) <= allowed) &
                       (kTwoPi * std::fabs(d1) <= allowed) & (r > 0.0f) & (denominator > 0.0f);
    const float z = r * r / (valid ? denominator : 1.0f);
    z_out[x] = valid ? z : 0.0f;
    amp_mean_out[x] = (m0 + m1 + m2) * (1.0f / 3.0f);
  }
}

DecodeStats DepthDecoder::decode(const RawFrame& frame, std::span<std::uint16_t> depth_mm) {
  if (settings_.bilateral_filter) {
    for (int y = 0; y < kHeight; ++y) {
      const std::size_t o = static_cast<std::size_t>(y) * kWidth;
      phasors_row(frame, y, row_a_.data(), row_b_.data(), row_amp_.data());
      for (std::size_t k = 0; k < 3; ++k) {
        std::memcpy(a_.data() + k * kPixels + o, row_a_.data() + k * kWidth, kWidth * sizeof(float));
        std::memcpy(b_.data() + k * kPixels + o, row_b_.data() + k * kWidth, kWidth * sizeof(float));
        std::memcpy(amp_.data() + k * kPixels + o, row_amp_.data() + k * kWidth, kWidth * sizeof(float));
      }
    }
    bilateral();
    for (std::size_t i = 0; i < kPixels; ++i) {
      const float a[3] = {fa_[i], fa_[kPixels + i], fa_[2 * kPixels + i]};
      const float b[3] = {fb_[i], fb_[kPixels + i], fb_[2 * kPixels + i]};
      const float m[3] = {amp_[i], amp_[kPixels + i], amp_[2 * kPixels + i]};
      depth_f_[i] = edge_flag_[i] ? 0.0f : depth_of(a, b, m, ray_scale_[i], emitter_term_mm_[i]);
      amp_mean_[i] = (m[0] + m[1] + m[2]) * (1.0f / 3.0f);
    }
  } else {
    for (int y = 0; y < kHeight; ++y) {
      phasors_row(frame, y, row_a_.data(), row_b_.data(), row_amp_.data());
      const std::size_t o = static_cast<std::size_t>(y) * kWidth;
      depth_row(row_a_.data(), row_b_.data(), row_amp_.data(), kWidth, ray_scale_.data() + o,
                emitter_term_mm_.data() + o, depth_f_.data() + o, amp_mean_.data() + o);
    }
  }
  if (settings_.edge_filter) edge_filter();
  return finish(depth_mm);
}

// Clip to the valid range and round to mm; columns 0 and 511 carry no data (§3.2).
DecodeStats DepthDecoder::finish(std::span<std::uint16_t> depth_mm) const {
  DecodeStats stats;
  const float lo = settings_.min_depth_mm, hi = settings_.max_depth_mm;
  for (int y = 0; y < kHeight; ++y) {
    const std::size_t o = static_cast<std::size_t>(y) * kWidth;
    for (std::size_t x = 0; x < kWidth; ++x) {
      const float z = depth_f_[o + x];
      const bool valid = z >= lo && z <= hi && x != 0 && x != kWidth - 1;
      depth_mm[o + x] = valid ? static_cast<std::uint16_t>(z + 0.5f) : 0;
      stats.valid_pixels += valid;
    }
  }
  return stats;
}

// Joint bilateral filter of each frequency's phasor over 3x3: Gaussian weights times
// exp(-7.21 d), d = (1 - cos of the angle between unit phasors) / 2; neighbours weaker than the
// amplitude minimum take no part. A pixel whose summed d reaches 2.5 at any frequency is an
// edge (dropped). Border pixels are copied.
void DepthDecoder::bilateral() {
  constexpr float kGauss[3][3] = {
      {0.1069973f, 0.1131098f, 0.1069973f}, {0.1131098f, 0.1195716f, 0.1131098f}, {0.1069973f, 0.1131098f, 0.1069973f}};
  constexpr float kExpScale = 1.442695f * 5.0f;
  constexpr float kMaxEdge = 2.5f;
  std::memcpy(fa_.data(), a_.data(), fa_.size() * sizeof(float));
  std::memcpy(fb_.data(), b_.data(), fb_.size() * sizeof(float));
  std::fill(edge_flag_.begin(), edge_flag_.end(), 0);
  for (std::size_t k = 0; k < 3; ++k) {
    const float* a = a_.data() + k * kPixels;
    const float* b = b_.data() + k * kPixels;
    const float* m = amp_.data() + k * kPixels;
    float* ua = unit_a_.data();
    float* ub = unit_b_.data();
    for (std::size_t i = 0; i < kPixels; ++i) {
      const float norm = std::sqrt(a[i] * a[i] + b[i] * b[i]);
      const float inv = norm > 0.0f ? 1.0f / norm : 0.0f;
      ua[i] = a[i] * inv;
      ub[i] = b[i] * inv;
    }
    for (int y = 1; y < kHeight - 1; ++y) {
      for (int x = 1; x < kWidth - 1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
        if (m[i] < settings_.individual_amplitude_min) continue;
        float sa = 0, sb = 0, sw = 0, sd = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const std::size_t n = static_cast<std::size_t>(static_cast<long>(i) + dy * kWidth + dx);
            const float d = 0.5f * (1.0f - (ua[i] * ua[n] + ub[i] * ub[n]));
            sd += d;
            if (m[n] < settings_.individual_amplitude_min) continue;
            const float w = kGauss[dy + 1][dx + 1] * fast_exp_neg(kExpScale * d);
            sa += w * a[n];
            sb += w * b[n];
            sw += w;
          }
        fa_[k * kPixels + i] = sa / sw;
        fb_[k * kPixels + i] = sb / sw;
        if (sd >= kMaxEdge) edge_flag_[i] = 1;
      }
    }
  }
}

// Edge-aware filter over 3x3 of the unclipped depth: where the amplitude varies (sigma / mean
// >= the threshold, the mean floored) and the depth jumps (a nearer and a farther neighbour, or
// a wide span), the pixel is a mixed return; a pixel with too many rejected neighbours is
// isolated. Reads a copy so that removals do not cascade.
void DepthDecoder::edge_filter() {
  std::memcpy(depth_in_.data(), depth_f_.data(), depth_in_.size() * sizeof(float));
  const float* z = depth_in_.data();
  const float* m = amp_mean_.data();
  for (int y = 1; y < kHeight - 1; ++y) {
    for (int x = 1; x < kWidth - 1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      if (z[i] <= 0.0f) continue;
      float sum = 0, sum2 = 0, lo = z[i], hi = z[i];
      int invalid = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::size_t n = static_cast<std::size_t>(static_cast<long>(i) + dy * kWidth + dx);
          sum += m[n];
          sum2 += m[n] * m[n];
          if (z[n] <= 0.0f) {
            ++invalid;
            continue;
          }
          lo = std::min(lo, z[n]);
          hi = std::max(hi, z[n]);
        }
      const float mean = sum / 9.0f;
      const float sigma = std::sqrt(std::max(0.0f, sum2 / 9.0f - mean * mean));
      const bool varies = sigma / std::max(mean, settings_.edge_amplitude_floor) >= settings_.edge_amplitude_variation;
      const bool flying = z[i] - lo > settings_.edge_near_jump_mm && hi - z[i] > settings_.edge_far_jump_mm;
      const bool edge = varies && (flying || hi - lo > settings_.edge_span_mm);
      if (edge || invalid > settings_.edge_max_invalid_neighbours) depth_f_[i] = 0.0f;
    }
  }
}

}  // namespace kiosk::hal::kinect2

namespace kiosk::hal::kinect2 {

DisagreementThreshold::DisagreementThreshold(float lo, float hi) {
  constexpr float kSlope = -0.5330578f, kOffset = 0.7694894f;
  for (std::size_t a = 0; a < value.size(); ++a) {
    const float amp = std::max(1.0f, static_cast<float>(a));
    value[a] = std::clamp(std::exp(kSlope * std::log(amp) + kOffset * 3.321928f), lo, hi);
  }
}

}  // namespace kiosk::hal::kinect2
