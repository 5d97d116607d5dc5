// The fast decoder (row kernels, vectorised, polynomial atan2, tables) against a straightforward
// reference kept here: one pixel at a time in double precision, the sheet's formulas as written
// (std::atan2, phasors from cos/sin of p0' + theta_j, the unwrapping as a search over the
// candidate wraps, std::exp in the filters and the confidence threshold). Both decode the same
// frames; they must agree on which pixels are valid and on their depth to the millimetre.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/pixel_layout.hpp"
#include "kinect2_scenes.hpp"

namespace kiosk::hal::kinect2 {
namespace {

constexpr double kPi = std::numbers::pi;

class ReferenceDecoder {
 public:
  ReferenceDecoder(const DeviceTables& tables, const DecoderSettings& s)
      : tables_(tables), s_(s), rays_(undistort_pixels(tables.params)), codes_(make_code_table()) {}

  std::vector<std::uint16_t> decode(const RawFrame& frame) const {
    std::vector<double> a(3 * kPixels), b(3 * kPixels), amp(3 * kPixels);
    for (std::size_t i = 0; i < kPixels; ++i) phasors(frame, i, &a[0], &b[0], &amp[0]);
    std::vector<char> edge(kPixels, 0);
    if (s_.bilateral_filter) bilateral(a, b, amp, edge);
    std::vector<double> z(kPixels), amp_mean(kPixels);
    for (std::size_t i = 0; i < kPixels; ++i) {
      const double pa[3] = {a[i], a[kPixels + i], a[2 * kPixels + i]};
      const double pb[3] = {b[i], b[kPixels + i], b[2 * kPixels + i]};
      const double pm[3] = {amp[i], amp[kPixels + i], amp[2 * kPixels + i]};
      z[i] = edge[i] ? 0.0 : depth(i, pa, pb, pm);
      amp_mean[i] = (pm[0] + pm[1] + pm[2]) / 3.0;
    }
    if (s_.edge_filter) z = edge_filter(z, amp_mean);
    std::vector<std::uint16_t> out(kPixels, 0);
    for (std::size_t i = 0; i < kPixels; ++i) {
      const std::size_t x = i % kWidth;
      if (x == 0 || x == kWidth - 1 || z[i] < s_.min_depth_mm || z[i] > s_.max_depth_mm) continue;
      out[i] = static_cast<std::uint16_t>(std::floor(z[i] + 0.5));
    }
    return out;
  }

 private:
  // The code of output pixel i in sub-image s, read as the sheet says (two u16 words).
  std::uint16_t code(const RawFrame& frame, int s, std::size_t i) const {
    const int x = static_cast<int>(i % kWidth), y = static_cast<int>(i / kWidth);
    const std::uint8_t* row = frame.bytes.data() + static_cast<std::size_t>(s) * kSubImageBytes +
                              static_cast<std::size_t>(stored_row(y)) * kRowBytes;
    const int bit = 11 * packed_slot(x);
    std::uint16_t w0, w1;
    std::memcpy(&w0, row + 2 * (bit >> 4), 2);
    std::memcpy(&w1, row + 2 * (bit >> 4) + 2, 2);
    const std::uint32_t both = w0 | (static_cast<std::uint32_t>(w1) << 16);
    return static_cast<std::uint16_t>((both >> (bit & 15)) & 0x7FF);
  }

  void phasors(const RawFrame& frame, std::size_t i, double* a, double* b, double* amp) const {
    constexpr double kScale[3] = {1.322581, 1.0, 1.612903};
    for (int k = 0; k < 3; ++k) {
      const double p0 = -static_cast<double>(tables_.p0.table[static_cast<std::size_t>(k)][i]) * 0.000031 * kPi;
      double sa = 0, sb = 0;
      bool saturated = false;
      for (int j = 0; j < 3; ++j) {
        const std::uint16_t c = code(frame, sub_image_of(k, j), i);
        saturated |= c == kSaturatedCode;
        const double theta = p0 + 2.0 * kPi * j / 3.0;
        sa += std::cos(theta) * codes_[c];
        sb += std::sin(-theta) * codes_[c];
      }
      const std::size_t at = static_cast<std::size_t>(k) * kPixels + i;
      a[at] = sa * kScale[k];
      b[at] = sb * kScale[k];
      amp[at] = saturated ? -1.0 : std::hypot(a[at], b[at]) * 0.6666667;
    }
  }

  double threshold(double amp) const {
    const double t = std::exp(-0.5330578 * std::log(std::max(1.0, std::floor(amp))) + 0.7694894 * std::log2(10.0));
    return std::clamp(t, static_cast<double>(s_.min_disagreement_rad), static_cast<double>(s_.max_disagreement_rad));
  }

  double depth(std::size_t i, const double* a, const double* b, const double* m) const {
    if (std::min({m[0], m[1], m[2]}) < s_.individual_amplitude_min || m[0] + m[1] + m[2] < s_.total_amplitude_min)
      return 0;
    double t[3];
    for (int k = 0; k < 3; ++k) {
      t[k] = std::atan2(b[k], a[k]) / (2 * kPi);
      if (t[k] < 0) t[k] += 1;
    }
    const double lambda[3] = {1875, 9375, 1250};
    // 80 and 120 MHz: the pair of wraps (of the first two 80 MHz ones) that agree best.
    double best0 = 0, best2 = 0;
    for (int n0 = 0; n0 < 2; ++n0) {
      const double r0 = lambda[0] * (t[0] + n0);
      const double r2 = lambda[2] * (t[2] + std::round(r0 / lambda[2] - t[2]));
      if (n0 == 0 || std::fabs(r0 - r2) < std::fabs(best0 - best2)) best0 = r0, best2 = r2;
    }
    const double w0 = m[0] * m[0] / (lambda[0] * lambda[0]), w1 = m[1] * m[1] / (lambda[1] * lambda[1]),
                 w2 = m[2] * m[2] / (lambda[2] * lambda[2]);
    double r02 = (w0 * best0 + w2 * best2) / (w0 + w2);
    if (r02 < 0) r02 += 3750;
    // 16 MHz: which of the five 3.75 m periods.
    double best_r = 0, best_d1 = 1e9;
    for (int n = 0; n < 5; ++n) {
      const double r = r02 + 3750.0 * n;
      const double v = r / lambda[1] - t[1];
      const double d1 = v - std::round(v);
      if (std::fabs(d1) < std::fabs(best_d1)) best_r = r, best_d1 = d1;
    }
    const double allowed = threshold(std::max({m[0], m[1], m[2]}));
    if (2 * kPi * std::fabs(best0 - best2) / lambda[0] > allowed || 2 * kPi * std::fabs(best_d1) > allowed) return 0;
    const double r = best_r - best_d1 * lambda[1] * w1 / (w0 + w1 + w2);
    const double s = std::sqrt(rays_.xu[i] * rays_.xu[i] + rays_.yu[i] * rays_.yu[i] + 1.0);
    const double denominator = r * s - 22.5 * rays_.xu[i];
    if (r <= 0 || denominator <= 0) return 0;
    return r * r / denominator;
  }

  void bilateral(std::vector<double>& a, std::vector<double>& b, const std::vector<double>& amp,
                 std::vector<char>& edge) const {
    const double gauss[3] = {0.1069973, 0.1131098, 0.1195716};  // corner, edge, centre
    std::vector<double> fa = a, fb = b;
    for (std::size_t k = 0; k < 3; ++k)
      for (int y = 1; y < kHeight - 1; ++y)
        for (int x = 1; x < kWidth - 1; ++x) {
          const std::size_t i = k * kPixels + static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
          if (amp[i] < s_.individual_amplitude_min) continue;
          double sa = 0, sb = 0, sw = 0, sd = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const std::size_t n = static_cast<std::size_t>(static_cast<long>(i) + dy * kWidth + dx);
              const double ni = std::hypot(a[i], b[i]), nn = std::hypot(a[n], b[n]);
              const double cos_angle = ni > 0 && nn > 0 ? (a[i] * a[n] + b[i] * b[n]) / (ni * nn) : 0.0;
              const double d = 0.5 * (1 - cos_angle);
              sd += d;
              if (amp[n] < s_.individual_amplitude_min) continue;
              const double w =
                  gauss[dx == 0 && dy == 0 ? 2 : 2 - std::abs(dx) - std::abs(dy)] * std::exp(-1.442695 * 5.0 * d);
              sa += w * a[n];
              sb += w * b[n];
              sw += w;
            }
          fa[i] = sa / sw;
          fb[i] = sb / sw;
          if (sd >= 2.5) edge[i % kPixels] = 1;
        }
    a = fa;
    b = fb;
  }

  std::vector<double> edge_filter(const std::vector<double>& z, const std::vector<double>& m) const {
    std::vector<double> out = z;
    for (int y = 1; y < kHeight - 1; ++y)
      for (int x = 1; x < kWidth - 1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
        if (z[i] <= 0) continue;
        double sum = 0, sum2 = 0, lo = z[i], hi = z[i];
        int invalid = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const std::size_t n = static_cast<std::size_t>(static_cast<long>(i) + dy * kWidth + dx);
            sum += m[n];
            sum2 += m[n] * m[n];
            if (z[n] <= 0) {
              ++invalid;
              continue;
            }
            lo = std::min(lo, z[n]);
            hi = std::max(hi, z[n]);
          }
        const double mean = sum / 9, sigma = std::sqrt(std::max(0.0, sum2 / 9 - mean * mean));
        const bool varies =
            sigma / std::max(mean, static_cast<double>(s_.edge_amplitude_floor)) >= s_.edge_amplitude_variation;
        const bool flying = z[i] - lo > s_.edge_near_jump_mm && hi - z[i] > s_.edge_far_jump_mm;
        if ((varies && (flying || hi - lo > s_.edge_span_mm)) || invalid > s_.edge_max_invalid_neighbours) out[i] = 0;
      }
    return out;
  }

  DeviceTables tables_;
  DecoderSettings s_;
  UndistortedRays rays_;
  std::array<float, 2048> codes_;
};

struct Agreement {
  std::size_t both_valid = 0, validity_differs = 0, depth_differs = 0;  // depth: by more than 1 mm
  int max_difference_mm = 0;
};

Agreement agree(const std::vector<std::uint16_t>& fast, const std::vector<std::uint16_t>& reference) {
  Agreement g;
  for (std::size_t i = 0; i < kPixels; ++i) {
    if ((fast[i] == 0) != (reference[i] == 0)) {
      ++g.validity_differs;
      continue;
    }
    if (fast[i] == 0) continue;
    ++g.both_valid;
    const int d = std::abs(static_cast<int>(fast[i]) - static_cast<int>(reference[i]));
    g.max_difference_mm = std::max(g.max_difference_mm, d);
    g.depth_differs += d > 1;
  }
  return g;
}

Agreement fast_against_reference(const DecoderSettings& settings, const SceneReturn& scene, std::uint32_t seed,
                                 double t_s) {
  const DeviceTables tables = make_synthetic_tables(seed, "0000000000" + std::to_string(seed % 100));
  const std::vector<std::uint16_t> truth = test::room_with_people(tables, t_s);
  RawFrame frame;
  RawFrameEncoder(tables, scene).encode(truth, frame);
  auto decoder = DepthDecoder::create(tables, settings);
  EXPECT_TRUE(decoder);
  std::vector<std::uint16_t> fast(kPixels, 0);
  decoder->decode(frame, fast);
  const Agreement g = agree(fast, ReferenceDecoder(tables, settings).decode(frame));
  std::printf("kinect2 fast vs reference: %zu both valid, %zu validity differs, %zu depth differs > 1 mm, max %d mm\n",
              g.both_valid, g.validity_differs, g.depth_differs, g.max_difference_mm);
  return g;
}

TEST(Kinect2DecoderReference, FiltersOffAgreesPixelForPixel) {
  for (std::uint32_t seed : {11u, 29u}) {
    const Agreement g = fast_against_reference({}, {}, seed, 1.5 * seed);
    ASSERT_GT(g.both_valid, kPixels / 2) << seed;
    EXPECT_LE(g.validity_differs, kPixels / 2000) << seed;  // <= 0.05 %: pixels on the threshold
    EXPECT_LE(g.depth_differs, g.both_valid / 2000) << seed;
    EXPECT_LE(g.max_difference_mm, 3) << seed;
  }
}

TEST(Kinect2DecoderReference, WeakReturnsNearTheConfidenceThresholdAgree) {
  SceneReturn weak;  // amplitudes where the threshold and amplitude tests decide
  weak.amplitude_at_1m = 25.0f;
  weak.amplitude_min = 2.0f;
  const Agreement g = fast_against_reference({}, weak, 7, 3.0);
  ASSERT_GT(g.both_valid, kPixels / 8);
  EXPECT_LE(g.validity_differs, kPixels / 500);
  EXPECT_LE(g.depth_differs, g.both_valid / 1000);
}

TEST(Kinect2DecoderReference, BothFiltersAgree) {
  DecoderSettings s;
  s.bilateral_filter = s.edge_filter = true;
  const Agreement g = fast_against_reference(s, {}, 11, 0.0);
  ASSERT_GT(g.both_valid, kPixels / 2);
  // The fast filter weight (1 - x/64)^64 against exp(-x): a rare pixel may round differently.
  EXPECT_LE(g.validity_differs, kPixels / 2000);
  EXPECT_LE(g.depth_differs, g.both_valid / 2000);
  EXPECT_LE(g.max_difference_mm, 3);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
