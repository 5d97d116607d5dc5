// Take loading: guide BVH, visitor track and annotation through the project's importers.
#include "dataset/take.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/file_io.hpp"

namespace kiosk::dataset {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    std::size_t p = line.find(sep, start);
    out.push_back(line.substr(start, p == std::string_view::npos ? p : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

bool parse_double(std::string_view s, double& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

Result<VisitorTrack> visitor_from_bvh(const std::string& path, double metres_per_unit) {
  capture::BvhReadOptions options;
  options.scale = metres_per_unit;
  auto bvh = capture::read_bvh(path, options);
  if (!bvh) return bvh.error();
  const Clip& c = bvh->clip;
  VisitorTrack track;
  for (int f = 0; f < c.frame_count(); ++f) {
    track.times_s.push_back(f / c.fps);
    track.positions_m.push_back(c.root_positions[f].cast<double>());
    const Eigen::Quaternionf q = c.local_rotations[static_cast<std::size_t>(f) * c.skeleton.joint_count()];
    track.facing.push_back((q * Eigen::Vector3f::UnitZ()).cast<double>().normalized());
  }
  return track;
}

}  // namespace

Eigen::Vector3d VisitorTrack::position_at(double t_s) const {
  if (times_s.empty()) return Eigen::Vector3d::Zero();
  if (t_s <= times_s.front()) return positions_m.front();
  if (t_s >= times_s.back()) return positions_m.back();
  auto it = std::upper_bound(times_s.begin(), times_s.end(), t_s);
  const std::size_t i = static_cast<std::size_t>(it - times_s.begin());
  const double t0 = times_s[i - 1], t1 = times_s[i];
  const double a = t1 > t0 ? (t_s - t0) / (t1 - t0) : 0.0;
  return positions_m[i - 1] * (1 - a) + positions_m[i] * a;
}

Result<VisitorTrack> parse_visitor_csv(std::string_view text, const std::string& name, double metres_per_unit) {
  VisitorTrack track;
  int line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? end : end - start);
    start = end == std::string_view::npos ? text.size() : end + 1;
    ++line_no;
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    if (line_no == 1 && line.find("time") != std::string_view::npos) continue;  // header
    auto cells = split(line, ',');
    double v[7];
    if (cells.size() != 7)
      return make_error(name + ":" + std::to_string(line_no) + ": expected 7 columns " +
                        "(time_s,x,y,z,facing_x,facing_y,facing_z)");
    for (int i = 0; i < 7; ++i)
      if (!parse_double(cells[static_cast<std::size_t>(i)], v[i]))
        return make_error(name + ":" + std::to_string(line_no) + ": column " + std::to_string(i + 1) +
                          ": not a number");
    if (!track.times_s.empty() && v[0] <= track.times_s.back())
      return make_error(name + ":" + std::to_string(line_no) + ": time_s must increase");
    Eigen::Vector3d facing(v[4], v[5], v[6]);
    if (facing.norm() < 1e-9) facing = Eigen::Vector3d::UnitZ();
    track.times_s.push_back(v[0]);
    track.positions_m.push_back(Eigen::Vector3d(v[1], v[2], v[3]) * metres_per_unit);
    track.facing.push_back(facing.normalized());
  }
  return track;
}

Result<VisitorTrack> read_visitor_csv(const std::string& path, double metres_per_unit) {
  auto text = read_file_text(path, kMaxTextFileBytes);
  if (!text) return text.error();
  return parse_visitor_csv(*text, path, metres_per_unit);
}

Result<VisitorTrack> read_visitor_track(const std::string& path, double metres_per_unit) {
  if (ends_with(path, ".bvh")) return visitor_from_bvh(path, metres_per_unit);
  return read_visitor_csv(path, metres_per_unit);
}

std::vector<std::string> labels_per_frame(const capture::Annotation& annotation, const std::string& track_name,
                                          double fps, int frame_count) {
  std::vector<std::string> labels(static_cast<std::size_t>(std::max(frame_count, 0)));
  const capture::AnnotationTrack* track = annotation.find_track(track_name);
  if (!track) return labels;
  for (const auto& e : track->elements) {
    const int f0 = std::max(0, static_cast<int>(std::ceil(e.start_s * fps - 1e-6)));
    const int f1 = std::min(frame_count, static_cast<int>(std::ceil(e.end_s * fps - 1e-6)));
    for (int f = f0; f < f1; ++f) labels[static_cast<std::size_t>(f)] = e.label;
  }
  return labels;
}

Result<TakeData> load_take(const Dataset& d, int index) {
  if (index < 0 || index >= static_cast<int>(d.takes.size()))
    return make_error(d.source + ": no take " + std::to_string(index));
  TakeData out;
  out.take = &d.takes[static_cast<std::size_t>(index)];
  const Take& t = *out.take;
  capture::BvhReadOptions options;
  options.scale = d.metres_per_unit;
  auto guide = capture::read_bvh(t.guide_path, options);
  if (!guide) return guide.error();
  out.guide = std::move(*guide);
  const double fps = out.guide.clip.fps;
  if (std::abs(fps - d.fps) > 0.01 * d.fps)
    return make_error(t.guide_path + ": frame rate " + std::to_string(fps) + " fps does not match dataset.fps " +
                      std::to_string(d.fps) + " of " + d.source);
  if (!t.visitor_path.empty()) {
    auto visitor = read_visitor_track(t.visitor_path, d.metres_per_unit);
    if (!visitor) return visitor.error();
    out.visitor = std::move(*visitor);
  }
  if (!t.annotation_path.empty()) {
    auto ann = capture::read_annotation(t.annotation_path, d.label_attribute);
    if (!ann) return ann.error();
    out.annotation = std::move(*ann);
    const capture::AnnotationTrack* states = out.annotation.find_track(d.state_track);
    if (!states)
      return make_error(t.annotation_path + ": no track \"" + d.state_track + "\" (states.track of " + d.source + ")");
    for (const auto& e : states->elements)
      if (std::find(d.states.begin(), d.states.end(), e.label) == d.states.end())
        return make_error(t.annotation_path + ": state \"" + e.label + "\" at " + std::to_string(e.start_s) +
                          " s is not in states.names of " + d.source);
  } else {
    capture::AnnotationTrack whole{d.state_track, {{0.0, out.guide.clip.duration_s() + 1.0 / fps, t.state}}};
    out.annotation.tracks.push_back(std::move(whole));
  }
  return out;
}

}  // namespace kiosk::dataset
