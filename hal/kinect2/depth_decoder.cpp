#include "hal/kinect2/depth_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>

#include "hal/kinect2/pixel_layout.hpp"

namespace kiosk::hal::kinect2 {

static_assert(std::endian::native == std::endian::little, "the unpacker reads LE words directly");
static_assert(packed_slot(4 * 5 + 3) == 5 + 128 * 3 && kRowBytes == 704, "unpack_row's groups follow this layout");

namespace {

// The row kernels are also built for AVX2 and picked at load time (GCC's ifunc clones) where
// the CPU has it: eight floats a step instead of SSE2's four. AVX2 without FMA, so both clones
// compute the same IEEE results bit for bit.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define KINECT2_ROW_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define KINECT2_ROW_KERNEL
#endif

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

// Round to nearest (ties to even) without a libm call: adding and subtracting 1.5 * 2^23
// leaves the integer part for |v| < 2^22 (nearbyint is a call on baseline x86-64; this is two
// vector adds). Needs strict IEEE evaluation, which every preset keeps (no -ffast-math).
inline float round_near(float v) {
  constexpr float kMagic = 12582912.0f;
  return (v + kMagic) - kMagic;
}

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
  d.p0_cos_.resize(3 * kPixels);
  d.p0_sin_.resize(3 * kPixels);
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < kPixels; ++i) {
      const double p0 = -static_cast<double>(tables.p0.table[k][i]) * kP0Scale;
      d.p0_cos_[k * kPixels + i] = static_cast<float>(std::cos(p0) * kAmplitudePerFrequency[k]);
      d.p0_sin_[k * kPixels + i] = static_cast<float>(std::sin(p0) * kAmplitudePerFrequency[k]);
    }
  const UndistortedRays rays = undistort_pixels(p);
  d.ray_scale_.resize(kPixels);
  d.emitter_term_mm_.resize(kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) {
    d.ray_scale_[i] = std::sqrt(rays.xu[i] * rays.xu[i] + rays.yu[i] * rays.yu[i] + 1.0f);
    d.emitter_term_mm_[i] = kEmitterBaselineTerm * rays.xu[i];
  }
  const std::size_t planes = settings.bilateral_filter ? 3 * kPixels : 0;
  for (auto* v : {&d.a_, &d.b_, &d.amp_, &d.fa_, &d.fb_}) v->resize(planes);
  d.edge_flag_.resize(kPixels);
  for (auto* v : {&d.depth_f_, &d.amp_mean_, &d.depth_in_, &d.unit_a_, &d.unit_b_}) v->resize(kPixels);
  d.row_m_.resize(9 * kWidth);
  for (auto* v : {&d.row_a_, &d.row_b_, &d.row_amp_}) v->resize(3 * kWidth);
  for (auto* v : {&d.row_z_, &d.row_disagreement_, &d.row_amax_}) v->resize(kWidth);
  d.threshold_ = DisagreementThreshold(settings.min_disagreement_rad, settings.max_disagreement_rad);
  return d;
}

// The nine measurements of output row y (sub-image s at m[s * kWidth + x]) through the code
// table; a saturated code reads kSaturatedValue. Pixels x = 4 i + c sit at slots i + 128 c, so
// for each c, eight consecutive i are 88 contiguous bits (11 bytes): two unaligned LE loads
// give all eight codes (the last group reads one byte past the row, still inside the frame).
void DepthDecoder::unpack_row(const RawFrame& frame, int y, float* m) const {
  const std::size_t row_offset = static_cast<std::size_t>(stored_row(y)) * kRowBytes;
  const float* table = code_value_.data();
  for (std::size_t s = 0; s < 9; ++s) {
    const std::uint8_t* row = frame.bytes.data() + s * kSubImageBytes + row_offset;
    float* out = m + s * kWidth;
    for (std::size_t c = 0; c < 4; ++c)
      for (std::size_t g = 0; g < kWidth / 32; ++g) {
        const std::uint8_t* p = row + 176 * c + 11 * g;
        std::uint64_t lo, hi;
        std::memcpy(&lo, p, 8);
        std::memcpy(&hi, p + 4, 8);
        float* o = out + 32 * g + c;
        o[0] = table[lo & 0x7FF];
        o[4] = table[(lo >> 11) & 0x7FF];
        o[8] = table[(lo >> 22) & 0x7FF];
        o[12] = table[(hi >> 1) & 0x7FF];
        o[16] = table[(hi >> 12) & 0x7FF];
        o[20] = table[(hi >> 23) & 0x7FF];
        o[24] = table[(hi >> 34) & 0x7FF];
        o[28] = table[(hi >> 45) & 0x7FF];
      }
  }
}

namespace {

// One frequency's phasor for a row: a + ib = e^{-i p0'} * sum_j m_j e^{-i theta_j} (the
// tables carry the frequency's amplitude factor); amplitude -1 marks a saturated measurement.
KINECT2_ROW_KERNEL void phasor_kernel(const float* __restrict m0, const float* __restrict m1,
                                      const float* __restrict m2, const float* __restrict pc,
                                      const float* __restrict ps, float* __restrict a, float* __restrict b,
                                      float* __restrict amp) {
  for (std::size_t x = 0; x < kWidth; ++x) {
    const float a0 = m0[x] - 0.5f * (m1[x] + m2[x]);
    const float b0 = kSin120 * (m2[x] - m1[x]);
    const float ar = a0 * pc[x] + b0 * ps[x];
    const float br = b0 * pc[x] - a0 * ps[x];
    const bool saturated = (m0[x] == kSaturatedValue) | (m1[x] == kSaturatedValue) | (m2[x] == kSaturatedValue);
    a[x] = ar;
    b[x] = br;
    amp[x] = saturated ? -1.0f : std::sqrt(ar * ar + br * br) * kAmplitudeScale;
  }
}

struct UnwrapLimits {
  float amp_min, total_min;
};

// The three-frequency unwrapping of a row: the depth (mm along the optical axis, unclipped,
// 0 = rejected by amplitude or geometry), the frequencies' larger disagreement (rad) and the
// strongest amplitude, for the confidence test that follows; a, b, amp hold the frequencies at
// k * stride + x; s = |ray| for z = 1, e = the emitter term (mm).
KINECT2_ROW_KERNEL void unwrap_kernel(const float* __restrict a, const float* __restrict b, const float* __restrict amp,
                                      std::size_t stride, const float* __restrict s, const float* __restrict e,
                                      UnwrapLimits lim, float* __restrict z_out, float* __restrict disagreement_out,
                                      float* __restrict amax_out, float* __restrict amp_mean_out) {
  for (std::size_t x = 0; x < kWidth; ++x) {
    const float m0 = amp[x], m1 = amp[stride + x], m2 = amp[2 * stride + x];
    const float t0 = cycles(b[x], a[x]), t1 = cycles(b[stride + x], a[stride + x]),
                t2 = cycles(b[2 * stride + x], a[2 * stride + x]);
    // 80 and 120 MHz agree every 3.75 m: two 80 MHz wraps to try, the nearest 120 MHz wrap each.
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
    // 16 MHz picks which 3.75 m period (of five in its 18.75 m): r02 + 3750 n must match its
    // phase. 3750 n mod 9375 steps through multiples j of 1875 as n = 3 j mod 5 (j = q mod 5),
    // in float arithmetic (exact on these small integers).
    const float q = round_near((kWavelengthMm[1] * t1 - r02) * (1.0f / 1875.0f));
    const float t = 3.0f * (q + 5000.0f);  // n = 3 q mod 5, from a positive multiple
    const float n = t - 5.0f * static_cast<float>(static_cast<int>(t * 0.2f + 0.01f));
    const float r_best = r02 + kPeriod02Mm * n;
    const float d1 = wrap_half(r_best * kInvWavelength1 - t1);
    const float r = r_best - d1 * kWavelengthMm[1] * w1 / (w0 + w1 + w2 + 1e-30f);
    const float denominator = r * s[x] - e[x];
    const bool valid = (m0 >= lim.amp_min) & (m1 >= lim.amp_min) & (m2 >= lim.amp_min) &
                       (m0 + m1 + m2 >= lim.total_min) & (r > 0.0f) & (denominator > 0.0f);
    const float z = r * r / (valid ? denominator : 1.0f);
    z_out[x] = valid ? z : 0.0f;
    disagreement_out[x] = std::max(kTwoPi * std::fabs(r0 - r2) * (1.0f / 1875.0f), kTwoPi * std::fabs(d1));
    amax_out[x] = std::max(0.0f, std::max(m0, std::max(m1, m2)));
    amp_mean_out[x] = (m0 + m1 + m2) * (1.0f / 3.0f);
  }
}

}  // namespace

void DepthDecoder::phasors_row(const float* m, std::size_t pixel0, float* a, float* b, float* amp,
                               std::size_t stride) const {
  for (std::size_t k = 0; k < 3; ++k) {
    const float* mk = m + 3 * k * kWidth;
    phasor_kernel(mk, mk + kWidth, mk + 2 * kWidth, p0_cos_.data() + k * kPixels + pixel0,
                  p0_sin_.data() + k * kPixels + pixel0, a + k * stride, b + k * stride, amp + k * stride);
  }
}

// Unwraps a row into depth_f_ / amp_mean_; the confidence test (a table of the strongest
// amplitude) and the bilateral's edge flags (when given) reject.
void DepthDecoder::depth_row(const float* a, const float* b, const float* amp, std::size_t stride, std::size_t pixel0,
                             const float* edge_flag) {
  float* z = depth_f_.data() + pixel0;
  unwrap_kernel(a, b, amp, stride, ray_scale_.data() + pixel0, emitter_term_mm_.data() + pixel0,
                {settings_.individual_amplitude_min, settings_.total_amplitude_min}, row_z_.data(),
                row_disagreement_.data(), row_amax_.data(), amp_mean_.data() + pixel0);
  for (std::size_t x = 0; x < kWidth; ++x) {
    const bool confident = row_disagreement_[x] <= threshold_(row_amax_[x]);
    z[x] = confident ? row_z_[x] : 0.0f;
  }
  if (edge_flag)
    for (std::size_t x = 0; x < kWidth; ++x) z[x] = edge_flag[x] > 0.0f ? 0.0f : z[x];
}

DecodeStats DepthDecoder::decode(const RawFrame& frame, std::span<std::uint16_t> depth_mm) {
  if (settings_.bilateral_filter) {
    for (int y = 0; y < kHeight; ++y) {
      const std::size_t o = static_cast<std::size_t>(y) * kWidth;
      unpack_row(frame, y, row_m_.data());
      phasors_row(row_m_.data(), o, a_.data() + o, b_.data() + o, amp_.data() + o, kPixels);
    }
    bilateral();
    for (int y = 0; y < kHeight; ++y) {
      const std::size_t o = static_cast<std::size_t>(y) * kWidth;
      depth_row(fa_.data() + o, fb_.data() + o, amp_.data() + o, kPixels, o, edge_flag_.data() + o);
    }
  } else {
    for (int y = 0; y < kHeight; ++y) {
      const std::size_t o = static_cast<std::size_t>(y) * kWidth;
      unpack_row(frame, y, row_m_.data());
      phasors_row(row_m_.data(), o, row_a_.data(), row_b_.data(), row_amp_.data(), kWidth);
      depth_row(row_a_.data(), row_b_.data(), row_amp_.data(), kWidth, o, nullptr);
    }
  }
  if (settings_.edge_filter) edge_filter();
  return finish(depth_mm);
}

// Clip to the valid range and round to mm; columns 0 and 511 carry no data (§3.2).
DecodeStats DepthDecoder::finish(std::span<std::uint16_t> depth_mm) const {
  DecodeStats stats;
  const float lo = settings_.min_depth_mm, hi = settings_.max_depth_mm;
  std::uint32_t valid_pixels = 0;
  for (std::size_t o = 0; o < kPixels; o += kWidth) {
    const float* z = depth_f_.data() + o;
    std::uint16_t* out = depth_mm.data() + o;
    for (std::size_t x = 0; x < kWidth; ++x) {
      const bool valid = (z[x] >= lo) & (z[x] <= hi);
      out[x] = static_cast<std::uint16_t>(valid ? static_cast<int>(z[x] + 0.5f) : 0);
      valid_pixels += valid ? 1u : 0u;
    }
    valid_pixels -= (out[0] != 0) + (out[kWidth - 1] != 0);
    out[0] = out[kWidth - 1] = 0;
  }
  stats.valid_pixels = valid_pixels;
  return stats;
}

namespace {

constexpr float kGauss[3][3] = {
    {0.1069973f, 0.1131098f, 0.1069973f}, {0.1131098f, 0.1195716f, 0.1131098f}, {0.1069973f, 0.1131098f, 0.1069973f}};
constexpr std::array<float, 9> kGaussTap = {kGauss[0][0], kGauss[0][1], kGauss[0][2], kGauss[1][0], kGauss[1][1],
                                            kGauss[1][2], kGauss[2][0], kGauss[2][1], kGauss[2][2]};
constexpr float kBilateralExpScale = 1.442695f * 5.0f;
constexpr float kBilateralMaxEdge = 2.5f;
// The 3x3 neighbourhood in the order the filters sum it (row above, own row, row below).
constexpr std::array<std::ptrdiff_t, 9> kTap = {-kWidth - 1, -kWidth,    -kWidth + 1, -1,        0,
                                                1,           kWidth - 1, kWidth,      kWidth + 1};

KINECT2_ROW_KERNEL void unit_phasors(const float* __restrict a, const float* __restrict b, float* __restrict ua,
                                     float* __restrict ub) {
  for (std::size_t i = 0; i < kPixels; ++i) {
    const float norm = std::sqrt(a[i] * a[i] + b[i] * b[i]);
    const float inv = norm > 0.0f ? 1.0f / norm : 0.0f;
    ua[i] = a[i] * inv;
    ub[i] = b[i] * inv;
  }
}

// One row of one frequency (pointers at the row's first pixel, neighbours at kTap offsets; edge
// becomes 1 where the row is an edge at this frequency): the nine taps unrolled in registers,
// so the x loop vectorises (restrict parameters: GCC ignores restrict on locals here).
KINECT2_ROW_KERNEL void bilateral_kernel(const float* __restrict ua, const float* __restrict ub,
                                         const float* __restrict a, const float* __restrict b,
                                         const float* __restrict m, float amp_min, float* __restrict fa,
                                         float* __restrict fb, float* __restrict edge) {
  for (std::ptrdiff_t x = 1; x < kWidth - 1; ++x) {
    float sa = 0, sb = 0, sw = 0, sd = 0;
    const float uax = ua[x], ubx = ub[x], ax = a[x], bx = b[x], mx = m[x];  // loaded once: vectorises
#pragma GCC unroll 9
    for (std::size_t t = 0; t < 9; ++t) {  // unrolled first, so that the x loop vectorises
      const std::ptrdiff_t n = x + kTap[t];
      const float d = 0.5f * (1.0f - (uax * ua[n] + ubx * ub[n]));
      sd += d;
      const float strong = m[n] >= amp_min ? 1.0f : 0.0f;
      const float w = kGaussTap[t] * strong * fast_exp_neg(kBilateralExpScale * d);
      sa += w * a[n];
      sb += w * b[n];
      sw += w;
    }
    const bool centre = mx >= amp_min;  // then sw > 0: the centre's own weight
    const float inv = 1.0f / (centre ? sw : 1.0f);
    fa[x] = centre ? sa * inv : ax;
    fb[x] = centre ? sb * inv : bx;
    edge[x] = centre && sd >= kBilateralMaxEdge ? 1.0f : edge[x];
  }
}

// The pixels the kernel leaves alone: first and last row, first and last column.
void copy_border(const float* from, float* to) {
  std::memcpy(to, from, kWidth * sizeof(float));
  std::memcpy(to + kPixels - kWidth, from + kPixels - kWidth, kWidth * sizeof(float));
  for (std::size_t o = kWidth; o < kPixels - kWidth; o += kWidth) {
    to[o] = from[o];
    to[o + kWidth - 1] = from[o + kWidth - 1];
  }
}

}  // namespace

// Joint bilateral filter of each frequency's phasor over 3x3: Gaussian weights times
// exp(-7.21 d), d = (1 - cos of the angle between unit phasors) / 2; neighbours weaker than the
// amplitude minimum take no part. A pixel whose summed d reaches 2.5 at any frequency is an
// edge (dropped). Border pixels and weak pixels are copied.
void DepthDecoder::bilateral() {
  std::fill(edge_flag_.begin(), edge_flag_.end(), 0.0f);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t plane = k * kPixels;
    copy_border(a_.data() + plane, fa_.data() + plane);
    copy_border(b_.data() + plane, fb_.data() + plane);
    unit_phasors(a_.data() + plane, b_.data() + plane, unit_a_.data(), unit_b_.data());
    for (std::size_t o = kWidth; o < kPixels - kWidth; o += kWidth)
      bilateral_kernel(unit_a_.data() + o, unit_b_.data() + o, a_.data() + plane + o, b_.data() + plane + o,
                       amp_.data() + plane + o, settings_.individual_amplitude_min, fa_.data() + plane + o,
                       fb_.data() + plane + o, edge_flag_.data() + o);
  }
}

namespace {

struct EdgeLimits {
  float amplitude_floor, amplitude_variation, near_jump, far_jump, span, max_invalid;
};

// One row: amplitude mean and sigma over 3x3, the valid neighbours' depth span, the count of
// rejected ones; z reads the unfiltered copy, out is written.
KINECT2_ROW_KERNEL void edge_kernel(const float* __restrict z, const float* __restrict m, float* __restrict out,
                                    EdgeLimits l) {
  for (std::ptrdiff_t x = 1; x < kWidth - 1; ++x) {
    float sum = 0, sum2 = 0, invalid = 0, lo = z[x], hi = z[x];
#pragma GCC unroll 9
    for (std::size_t t = 0; t < 9; ++t) {  // unrolled first, so that the x loop vectorises
      const std::ptrdiff_t n = x + kTap[t];
      sum += m[n];
      sum2 += m[n] * m[n];
      const bool bad = z[n] <= 0.0f;
      invalid += bad ? 1.0f : 0.0f;
      lo = bad ? lo : std::min(lo, z[n]);
      hi = bad ? hi : std::max(hi, z[n]);
    }
    const float mean = sum / 9.0f;
    const float sigma = std::sqrt(std::max(0.0f, sum2 / 9.0f - mean * mean));
    const bool varies = sigma / std::max(mean, l.amplitude_floor) >= l.amplitude_variation;
    const bool flying = (z[x] - lo > l.near_jump) & (hi - z[x] > l.far_jump);
    const bool edge = varies & (flying | (hi - lo > l.span));
    const bool drop = (z[x] > 0.0f) & (edge | (invalid > l.max_invalid));
    out[x] = drop ? 0.0f : out[x];
  }
}

}  // namespace

// Edge-aware filter over 3x3 of the unclipped depth: where the amplitude varies (sigma / mean
// >= the threshold, the mean floored) and the depth jumps (a nearer and a farther neighbour, or
// a wide span), the pixel is a mixed return; a pixel with too many rejected neighbours is
// isolated. Reads a copy so that removals do not cascade.
void DepthDecoder::edge_filter() {
  std::memcpy(depth_in_.data(), depth_f_.data(), depth_in_.size() * sizeof(float));
  const DecoderSettings& st = settings_;
  const EdgeLimits limits{st.edge_amplitude_floor, st.edge_amplitude_variation,
                          st.edge_near_jump_mm,    st.edge_far_jump_mm,
                          st.edge_span_mm,         static_cast<float>(st.edge_max_invalid_neighbours)};
  for (std::size_t o = kWidth; o < kPixels - kWidth; o += kWidth)
    edge_kernel(depth_in_.data() + o, amp_mean_.data() + o, depth_f_.data() + o, limits);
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
