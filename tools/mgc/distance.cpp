// Windowed frame distance by tiles of Gram matrices, local minima, and the per-pair reference.
#include "mgc/distance.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace kiosk::mgc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Everything a tile needs, shared read-only by the threads.
struct Context {
  const StatePoses* poses = nullptr;
  int n = 0, k = 0, m = 0, min_gap = 0;
  bool align = false;
  double weight_total = 0;           // k * sum w
  double max_w = 0;                  // W above this is not kept
  Eigen::MatrixXd xz, zx, y;         // aligned mode: [x z], [z -x], [y]
  std::vector<char> window_ok;       // window i .. i+k-1 inside one run
  std::vector<double> sum_sq;        // windowed |p|^2
  std::vector<double> sum_x, sum_z;  // windowed sum of w x, w z (aligned mode)
};

// Windowed sums over [i, i+k) of a per-frame value.
std::vector<double> window_sums(const Eigen::VectorXd& per_frame, int k) {
  const auto n = per_frame.size();
  std::vector<double> prefix(static_cast<std::size_t>(n) + 1, 0.0), out(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index i = 0; i < n; ++i)
    prefix[static_cast<std::size_t>(i) + 1] = prefix[static_cast<std::size_t>(i)] + per_frame[i];
  for (Eigen::Index i = 0; i + k <= n; ++i)
    out[static_cast<std::size_t>(i)] = prefix[static_cast<std::size_t>(i + k)] - prefix[static_cast<std::size_t>(i)];
  return out;
}

Context make_context(const StatePoses& poses, const DistanceOptions& options) {
  Context c;
  c.poses = &poses;
  c.n = poses.rows();
  c.k = std::max(1, options.window_frames);
  c.m = poses.joints();
  c.min_gap = options.min_jump_frames > 0 ? options.min_jump_frames : c.k;
  c.align = options.align_2d;
  c.weight_total = c.k * poses.weight_sum();
  c.max_w = options.max_candidate_rms_m * options.max_candidate_rms_m * c.weight_total;
  c.window_ok.resize(static_cast<std::size_t>(c.n));
  for (int i = 0; i < c.n; ++i)
    c.window_ok[static_cast<std::size_t>(i)] =
        poses.segment_end[static_cast<std::size_t>(i)] >= static_cast<std::uint32_t>(i + c.k);
  c.sum_sq = window_sums(poses.positions.rowwise().squaredNorm(), c.k);
  if (c.align) {
    const Eigen::MatrixXd& p = poses.positions;
    const int m = c.m;
    c.xz.resize(c.n, 2 * m);
    c.xz << p.leftCols(m), p.rightCols(m);
    c.zx.resize(c.n, 2 * m);
    c.zx << p.rightCols(m), -p.leftCols(m);
    c.y = p.middleCols(m, m);
    // sum_joints w x = sum_joints sqrt(w) * (sqrt(w) x)
    c.sum_x = window_sums(p.leftCols(m) * poses.sqrt_weights, c.k);
    c.sum_z = window_sums(p.rightCols(m) * poses.sqrt_weights, c.k);
  }
  return c;
}

// In place: s(r, c) = g(r, c) + s(r-1, c-1), then out(r, c) = sum of g over the k-long diagonal
// starting at (r, c). Column-major, so each step is a vectorised column add.
void diagonal_window(Eigen::MatrixXd& s, int k, int out_rows, int out_cols, Eigen::MatrixXd& out) {
  const Eigen::Index nr = s.rows();
  for (Eigen::Index c = 1; c < s.cols(); ++c) s.col(c).tail(nr - 1) += s.col(c - 1).head(nr - 1);
  out.resize(out_rows, out_cols);
  for (int c = 0; c < out_cols; ++c) {
    for (int r = 0; r < out_rows; ++r) {
      const int re = r + k - 1, ce = c + k - 1;
      if (re >= nr || ce >= s.cols()) {
        out(r, c) = 0;
        continue;
      }
      out(r, c) = s(re, ce) - (r > 0 && c > 0 ? s(r - 1, c - 1) : 0.0);
    }
  }
}

struct TileBuffers {
  Eigen::MatrixXd g, g2, g3;      // Gram products (then their diagonal prefix sums)
  Eigen::MatrixXd w, wy, wh, wc;  // windowed values
};

struct Tile {
  int r0, r1, c0, c1;
};

// The best alignment (Kovar): yaw about +y and x/z offset taking window j onto window i, from
// the windowed sums; returns the aligned W.
double aligned_distance(const Context& c, int i, int j, double gy, double gh, double gc, double* yaw, double* ox,
                        double* oz) {
  const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
  const double wt = c.weight_total;
  const double xi = c.sum_x[ui], zi = c.sum_z[ui], xj = c.sum_x[uj], zj = c.sum_z[uj];
  const double a = gc - (xi * zj - zi * xj) / wt;
  const double b = gh - (xi * xj + zi * zj) / wt;
  const double theta = std::atan2(a, b);  // atan2, not atan: the quadrant matters
  if (yaw) {
    *yaw = theta;
    const double ct = std::cos(theta), st = std::sin(theta);
    *ox = (xi - (ct * xj + st * zj)) / wt;
    *oz = (zi - (-st * xj + ct * zj)) / wt;
  }
  return c.sum_sq[ui] - (xi * xi + zi * zi) / wt + c.sum_sq[uj] - (xj * xj + zj * zj) / wt - 2.0 * gy -
         2.0 * std::sqrt(a * a + b * b);
}

void scan_tile(const Context& c, const Tile& t, TileBuffers& buf, std::vector<Candidate>& out) {
  const int wr0 = std::max(t.r0 - 1, 0), wr1 = std::min(t.r1 + 1, c.n);
  const int wc0 = std::max(t.c0 - 1, 0), wc1 = std::min(t.c1 + 1, c.n);
  const int gr1 = std::min(wr1 + c.k - 1, c.n), gc1 = std::min(wc1 + c.k - 1, c.n);
  const int nr = gr1 - wr0, nc = gc1 - wc0, orows = wr1 - wr0, ocols = wc1 - wc0;
  const Eigen::MatrixXd& p = c.poses->positions;
  if (!c.align) {
    buf.g.noalias() = p.middleRows(wr0, nr) * p.middleRows(wc0, nc).transpose();
    diagonal_window(buf.g, c.k, orows, ocols, buf.w);
    for (int cc = 0; cc < ocols; ++cc)
      for (int r = 0; r < orows; ++r) {
        const int i = wr0 + r, j = wc0 + cc;
        const bool ok = c.window_ok[static_cast<std::size_t>(i)] && c.window_ok[static_cast<std::size_t>(j)];
        buf.w(r, cc) = ok ? std::max(0.0, c.sum_sq[static_cast<std::size_t>(i)] +
                                              c.sum_sq[static_cast<std::size_t>(j)] - 2.0 * buf.w(r, cc))
                          : kInf;
      }
  } else {
    buf.g.noalias() = c.y.middleRows(wr0, nr) * c.y.middleRows(wc0, nc).transpose();
    buf.g2.noalias() = c.xz.middleRows(wr0, nr) * c.xz.middleRows(wc0, nc).transpose();
    buf.g3.noalias() = c.xz.middleRows(wr0, nr) * c.zx.middleRows(wc0, nc).transpose();
    diagonal_window(buf.g, c.k, orows, ocols, buf.wy);
    diagonal_window(buf.g2, c.k, orows, ocols, buf.wh);
    diagonal_window(buf.g3, c.k, orows, ocols, buf.wc);
    buf.w.resize(orows, ocols);
    for (int cc = 0; cc < ocols; ++cc)
      for (int r = 0; r < orows; ++r) {
        const int i = wr0 + r, j = wc0 + cc;
        const bool ok = c.window_ok[static_cast<std::size_t>(i)] && c.window_ok[static_cast<std::size_t>(j)];
        buf.w(r, cc) = ok ? std::max(0.0, aligned_distance(c, i, j, buf.wy(r, cc), buf.wh(r, cc), buf.wc(r, cc),
                                                           nullptr, nullptr, nullptr))
                          : kInf;
      }
  }
  for (int i = t.r0; i < t.r1; ++i) {
    for (int j = std::max(t.c0, i + c.min_gap); j < t.c1; ++j) {
      const double v = buf.w(i - wr0, j - wc0);
      if (!(v <= c.max_w)) continue;
      bool minimum = true;
      for (int di = -1; di <= 1 && minimum; ++di)
        for (int dj = -1; dj <= 1 && minimum; ++dj) {
          if ((di == 0 && dj == 0) || i + di < wr0 || i + di >= wr1 || j + dj < wc0 || j + dj >= wc1) continue;
          const double u = buf.w(i + di - wr0, j + dj - wc0);
          const bool earlier = di < 0 || (di == 0 && dj < 0);  // ties go to the first of a plateau
          minimum = earlier ? v < u : v <= u;
        }
      if (!minimum) continue;
      Candidate cand;
      cand.i = static_cast<std::uint32_t>(i);
      cand.j = static_cast<std::uint32_t>(j);
      cand.rms_m = static_cast<float>(std::sqrt(v / c.weight_total));
      if (c.align) {
        double yaw = 0, ox = 0, oz = 0;
        (void)aligned_distance(c, i, j, buf.wy(i - wr0, j - wc0), buf.wh(i - wr0, j - wc0), buf.wc(i - wr0, j - wc0),
                               &yaw, &ox, &oz);
        cand.yaw_rad = static_cast<float>(yaw);
        cand.offset_x_m = static_cast<float>(ox);
        cand.offset_z_m = static_cast<float>(oz);
      }
      out.push_back(cand);
    }
  }
}

std::vector<Tile> upper_tiles(const Context& c, int tile) {
  std::vector<Tile> tiles;
  for (int r0 = 0; r0 < c.n; r0 += tile)
    for (int c0 = r0; c0 < c.n; c0 += tile) {
      const Tile t{r0, std::min(r0 + tile, c.n), c0, std::min(c0 + tile, c.n)};
      if (t.c1 - 1 - t.r0 >= c.min_gap) tiles.push_back(t);
    }
  return tiles;
}

}  // namespace

std::vector<Candidate> find_local_minima(const StatePoses& poses, const DistanceOptions& options,
                                         DistanceStats* stats) {
  const Context c = make_context(poses, options);
  const std::vector<Tile> tiles = upper_tiles(c, std::max(16, options.tile));
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(tiles.size())));
  std::vector<std::vector<Candidate>> found(static_cast<std::size_t>(threads));
  std::atomic<std::size_t> next{0};
  auto worker = [&](int id) {
    TileBuffers buf;
    for (std::size_t t = next++; t < tiles.size(); t = next++)
      scan_tile(c, tiles[t], buf, found[static_cast<std::size_t>(id)]);
  };
  std::vector<std::thread> pool;
  for (int id = 1; id < threads; ++id) pool.emplace_back(worker, id);
  worker(0);
  for (auto& th : pool) th.join();
  std::vector<Candidate> all;
  for (auto& f : found) all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end(),
            [](const Candidate& a, const Candidate& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  if (stats) {
    const auto n = static_cast<std::uint64_t>(c.n), gap = static_cast<std::uint64_t>(std::min(c.min_gap, c.n));
    stats->pairs_evaluated = (n - gap) * (n - gap + 1) / 2;
    stats->tiles = static_cast<int>(tiles.size());
    stats->threads_used = threads;
  }
  return all;
}

double reference_window_distance(const StatePoses& poses, int i, int j, int window, bool align_2d, double* yaw_rad,
                                 double* offset_x_m, double* offset_z_m) {
  const int m = poses.joints();
  const Eigen::MatrixXd& p = poses.positions;
  const Eigen::VectorXd& sw = poses.sqrt_weights;
  // Unweighted coordinates of joint `q` in frame `f`.
  auto at = [&](int f, int axis, int q) { return sw[q] > 0 ? p(f, axis * m + q) / sw[q] : 0.0; };
  double theta = 0, x0 = 0, z0 = 0;
  if (align_2d) {
    double sw_total = 0, xi = 0, zi = 0, xj = 0, zj = 0, a = 0, b = 0;
    for (int t = 0; t < window; ++t)
      for (int q = 0; q < m; ++q) {
        const double w = sw[q] * sw[q];
        const double x = at(i + t, 0, q), z = at(i + t, 2, q), x2 = at(j + t, 0, q), z2 = at(j + t, 2, q);
        sw_total += w;
        xi += w * x, zi += w * z, xj += w * x2, zj += w * z2;
        a += w * (x * z2 - z * x2);
        b += w * (x * x2 + z * z2);
      }
    theta = std::atan2(a - (xi * zj - zi * xj) / sw_total, b - (xi * xj + zi * zj) / sw_total);
    x0 = (xi - (std::cos(theta) * xj + std::sin(theta) * zj)) / sw_total;
    z0 = (zi - (-std::sin(theta) * xj + std::cos(theta) * zj)) / sw_total;
  }
  const double ct = std::cos(theta), st = std::sin(theta);
  double sum = 0;
  for (int t = 0; t < window; ++t)
    for (int q = 0; q < m; ++q) {
      const double w = sw[q] * sw[q];
      const double x2 = at(j + t, 0, q), z2 = at(j + t, 2, q);
      const double dx = at(i + t, 0, q) - (ct * x2 + st * z2 + x0);
      const double dy = at(i + t, 1, q) - at(j + t, 1, q);
      const double dz = at(i + t, 2, q) - (-st * x2 + ct * z2 + z0);
      sum += w * (dx * dx + dy * dy + dz * dz);
    }
  if (yaw_rad) *yaw_rad = theta;
  if (offset_x_m) *offset_x_m = x0;
  if (offset_z_m) *offset_z_m = z0;
  return sum;
}

std::vector<Candidate> reference_local_minima(const StatePoses& poses, const DistanceOptions& options, int limit) {
  const int n = std::min(limit, poses.rows());
  const int k = std::max(1, options.window_frames);
  const int gap = options.min_jump_frames > 0 ? options.min_jump_frames : k;
  const double weight_total = k * poses.weight_sum();
  const double max_w = options.max_candidate_rms_m * options.max_candidate_rms_m * weight_total;
  auto ok = [&](int i) { return poses.segment_end[static_cast<std::size_t>(i)] >= static_cast<std::uint32_t>(i + k); };
  Eigen::MatrixXd w = Eigen::MatrixXd::Constant(n, n, kInf);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (ok(i) && ok(j)) w(i, j) = reference_window_distance(poses, i, j, k, options.align_2d);
  std::vector<Candidate> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + gap; j < n; ++j) {
      const double v = w(i, j);
      if (!(v <= max_w)) continue;
      bool minimum = true;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          if ((di == 0 && dj == 0) || i + di < 0 || i + di >= n || j + dj < 0 || j + dj >= n) continue;
          const bool earlier = di < 0 || (di == 0 && dj < 0);
          if (earlier ? !(v < w(i + di, j + dj)) : !(v <= w(i + di, j + dj))) minimum = false;
        }
      if (!minimum) continue;
      Candidate c;
      c.i = static_cast<std::uint32_t>(i);
      c.j = static_cast<std::uint32_t>(j);
      c.rms_m = static_cast<float>(std::sqrt(v / weight_total));
      if (options.align_2d) {
        double yaw, ox, oz;
        reference_window_distance(poses, i, j, k, true, &yaw, &ox, &oz);
        c.yaw_rad = static_cast<float>(yaw), c.offset_x_m = static_cast<float>(ox),
        c.offset_z_m = static_cast<float>(oz);
      }
      out.push_back(c);
    }
  return out;
}

}  // namespace kiosk::mgc
