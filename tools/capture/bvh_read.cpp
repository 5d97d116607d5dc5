// BVH import: HIERARCHY (bvh_hierarchy.cpp), then the MOTION header and frame lines, converted
// frame by frame into a Clip (root position + local quaternions, metres).
//
// Translations of non-root joints. A clip has one translation per frame, the root's; every
// other joint sits at a fixed rest offset. A non-root joint with position channels gets as rest
// offset its effective translation at frame 0 (the values when they include the OFFSET, OFFSET
// + values when they are added to it; see JointPositionMode). Its per-frame variation is then
// dropped (BvhInfo::max_dropped_translation_m says how much), with one exception: when the root
// has exactly one child and that child has position channels (Bandai-Namco: a still
// "joint_Root" on the floor and a "Hips" that carries the walk), the child's motion relative
// to frame 0 is folded into the root position. That is exact for the child and everything
// below it; only the root joint itself then follows the child (BvhInfo::folded_joint).
#include <cmath>
#include <filesystem>
#include <system_error>

#include "capture/bvh.hpp"
#include "capture/bvh_hierarchy.hpp"
#include "capture/bvh_lexer.hpp"
#include "capture/euler.hpp"
#include "core/file_io.hpp"

namespace kiosk::capture {

using detail::Channel;
using detail::Lexer;
using detail::RawHierarchy;
using detail::RawJoint;
using detail::Token;

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct MotionHeader {
  long long frames = 0;
  double frame_time_s = 0;
};

std::string quoted(std::string_view text) {
  return text.empty() ? "end of file" : "'" + std::string(text.substr(0, 40)) + "'";
}

// "Frames: N" / "Frame Time: T", with or without a space before the colon.
Status expect_label(Lexer& lex, std::string_view first, std::string_view second) {
  const Token t = lex.next();
  std::string label(t.text);
  if (!second.empty()) {
    if (t.text != first)
      return lex.error(t.line,
                       "expected '" + std::string(first) + " " + std::string(second) + ":', found " + quoted(t.text));
    label = std::string(lex.next().text);
    first = second;
  }
  if (label == std::string(first) + ":") return {};
  if (label == first && lex.next().text == ":") return {};
  return lex.error(t.line, "expected '" + std::string(first) + ":'");
}

// Frame lines past the count in "Frames:" that are taken as an exporter's quirk (see parse_bvh).
constexpr int kToleratedExtraFrameLines = 1;

Result<MotionHeader> parse_motion_header(Lexer& lex) {
  const Token motion = lex.next();
  if (motion.text == "ROOT") return lex.error(motion.line, "several roots are not supported");
  if (motion.text != "MOTION") return lex.error(motion.line, "missing MOTION: found " + quoted(motion.text));
  MotionHeader h;
  if (Status st = expect_label(lex, "Frames", ""); !st) return st.error();
  const Token frames = lex.next();
  const std::optional<double> n = detail::parse_double(frames.text);
  if (!n || *n != std::floor(*n))
    return lex.error(frames.line, "Frames: expected a whole number, found " + quoted(frames.text));
  if (*n <= 0) return lex.error(frames.line, "Frames: must be positive, found " + quoted(frames.text));
  if (*n > 1e12) return lex.error(frames.line, "absurd size: Frames: " + std::string(frames.text));
  h.frames = static_cast<long long>(*n);
  if (Status st = expect_label(lex, "Frame", "Time"); !st) return st.error();
  const Token time = lex.next();
  const std::optional<double> t = detail::parse_double(time.text);
  if (!t || !std::isfinite(*t) || *t <= 0) {
    return lex.error(time.line, "Frame Time: expected a positive number, found " + quoted(time.text));
  }
  h.frame_time_s = *t;
  lex.rest_of_line();  // the frame lines start on the next line
  return h;
}

// Refuses sizes that cannot be real before anything is allocated: every value takes at least
// two bytes ("0 "), so the remaining text bounds the frame count.
Status check_sizes(const Lexer& lex, const RawHierarchy& h, const MotionHeader& m, const BvhReadOptions& options) {
  if (h.value_count == 0) return lex.error(lex.line(), "the hierarchy has no channels");
  const double values = static_cast<double>(m.frames) * h.value_count;
  if (values > static_cast<double>(options.max_values)) {
    return lex.error(lex.line(), "absurd size: " + std::to_string(m.frames) + " frames x " +
                                     std::to_string(h.value_count) + " channels is over the cap of " +
                                     std::to_string(options.max_values) + " values");
  }
  if (values * 2 > static_cast<double>(lex.remaining_bytes()) + 1) {
    return lex.error(lex.line(), "truncated: " + std::to_string(m.frames) + " frames of " +
                                     std::to_string(h.value_count) + " values cannot fit in the " +
                                     std::to_string(lex.remaining_bytes()) + " bytes left");
  }
  return {};
}

// Reads the next non-blank line into `values` (exactly values.size() numbers).
Status read_frame_line(Lexer& lex, long long frame, std::vector<double>& values) {
  Token line;
  do {
    if (lex.at_end()) {
      return lex.error(lex.line(), "truncated: frame " + std::to_string(frame) + " is missing");
    }
    line = lex.rest_of_line();
  } while (line.text.find_first_not_of(" \t\r\f\v") == std::string_view::npos);
  std::size_t count = 0;
  std::size_t pos = 0;
  const std::string_view text = line.text;
  while (true) {
    while (pos < text.size() && Lexer::is_space(text[pos])) ++pos;
    if (pos >= text.size()) break;
    std::size_t end = pos;
    while (end < text.size() && !Lexer::is_space(text[end])) ++end;
    if (count >= values.size()) {
      return lex.error(
          line.line, "frame " + std::to_string(frame) + " has more than " + std::to_string(values.size()) + " values");
    }
    const std::string_view token = text.substr(pos, end - pos);
    const std::optional<double> v = detail::parse_double(token);
    if (!v) return lex.error(line.line, "frame " + std::to_string(frame) + ": not a number: " + quoted(token));
    if (!std::isfinite(*v))
      return lex.error(line.line, "frame " + std::to_string(frame) + ": value is NaN or infinite");
    values[count++] = *v;
    pos = end;
  }
  if (count != values.size()) {
    return lex.error(line.line, "frame " + std::to_string(frame) + " has " + std::to_string(count) +
                                    " values, expected " + std::to_string(values.size()));
  }
  return {};
}

bool has_position(const RawJoint& j) {
  for (Channel c : j.channels) {
    if (detail::is_position(c)) return true;
  }
  return false;
}

// The joint's translation (file units) on a frame: each axis with a position channel is the
// value (absolute) or OFFSET + value (additive); axes without one keep the OFFSET.
Eigen::Vector3d translation(const RawJoint& j, const std::vector<double>& values, bool absolute) {
  Eigen::Vector3d t = j.offset;
  for (std::size_t n = 0; n < j.channels.size(); ++n) {
    const Channel c = j.channels[n];
    if (!detail::is_position(c)) continue;
    const double v = values[static_cast<std::size_t>(j.first_value) + n];
    const int axis = detail::channel_axis(c);
    t[axis] = absolute ? v : j.offset[axis] + v;
  }
  return t;
}

// Product of the rotation channels in file order (Zrotation Xrotation Yrotation => Rz Rx Ry).
Eigen::Quaterniond rotation(const RawJoint& j, const std::vector<double>& values) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t n = 0; n < j.channels.size(); ++n) {
    const Channel c = j.channels[n];
    if (detail::is_position(c)) continue;
    const double angle = values[static_cast<std::size_t>(j.first_value) + n] * kDegToRad;
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(detail::channel_axis(c))));
  }
  return q.normalized();
}

// Values closer to the OFFSET than to zero at frame 0, summed over every non-root joint with
// position channels, mean the file writes absolute translations.
JointPositionMode detect_mode(const RawHierarchy& h, const std::vector<double>& frame0) {
  double distance_to_offset = 0;
  double distance_to_zero = 0;
  for (std::size_t i = 1; i < h.joints.size(); ++i) {
    const RawJoint& j = h.joints[i];
    for (std::size_t n = 0; n < j.channels.size(); ++n) {
      if (!detail::is_position(j.channels[n])) continue;
      const double v = frame0[static_cast<std::size_t>(j.first_value) + n];
      distance_to_offset += std::abs(v - j.offset[detail::channel_axis(j.channels[n])]);
      distance_to_zero += std::abs(v);
    }
  }
  return distance_to_offset < distance_to_zero ? JointPositionMode::kAbsolute : JointPositionMode::kAddToOffset;
}

int folded_child(const RawHierarchy& h) {
  int child = -1;
  for (std::size_t i = 1; i < h.joints.size(); ++i) {
    if (h.joints[i].parent != 0) continue;
    if (child >= 0) return -1;
    child = static_cast<int>(i);
  }
  return child >= 0 && has_position(h.joints[static_cast<std::size_t>(child)]) ? child : -1;
}

std::string channel_list(const RawJoint& j) {
  std::string out;
  for (Channel c : j.channels) {
    if (!out.empty()) out += ' ';
    out += detail::channel_name(c);
  }
  return out;
}

// 1 / 0.0083333 is 120.0005: a rate within 0.01 % of a whole number is taken as that number.
double rate_from_frame_time(double frame_time_s) {
  const double fps = 1.0 / frame_time_s;
  const double whole = std::round(fps);
  return whole >= 1 && std::abs(fps - whole) <= 1e-4 * whole ? whole : fps;
}

class Converter {
 public:
  Converter(const RawHierarchy& h, const BvhReadOptions& options, BvhClip& out) : h_(h), options_(options), out_(out) {}

  void first_frame(const std::vector<double>& values) {
    const JointPositionMode mode =
        options_.joint_positions == JointPositionMode::kDetect ? detect_mode(h_, values) : options_.joint_positions;
    absolute_ = mode == JointPositionMode::kAbsolute;
    out_.info.joint_positions_used = mode;
    fold_ = folded_child(h_);
    Skeleton& s = out_.clip.skeleton;
    for (const RawJoint& j : h_.joints) {
      s.names.push_back(j.name);
      s.parents.push_back(j.parent);
      s.is_end_site.push_back(j.end_site);
      const bool moves = j.parent >= 0 && has_position(j);
      const Eigen::Vector3d rest = moves ? translation(j, values, absolute_) : j.offset;
      rest_.push_back(rest);
      s.rest_offsets.push_back((rest * options_.scale).cast<float>());
      out_.info.channels.push_back(channel_list(j));
    }
    if (fold_ >= 0) out_.info.folded_joint = h_.joints[static_cast<std::size_t>(fold_)].name;
  }

  bool add_frame(const std::vector<double>& values) {
    const RawJoint& root = h_.joints[0];
    Eigen::Vector3d root_position = translation(root, values, absolute_);
    const Eigen::Quaterniond root_rotation = rotation(root, values);
    for (std::size_t i = 0; i < h_.joints.size(); ++i) {
      const RawJoint& j = h_.joints[i];
      out_.clip.local_rotations.push_back(i == 0 ? root_rotation.cast<float>() : rotation(j, values).cast<float>());
      if (i == 0 || !has_position(j)) continue;
      const Eigen::Vector3d delta = translation(j, values, absolute_) - rest_[i];
      if (static_cast<int>(i) == fold_) {
        root_position += root_rotation * delta;
      } else {
        out_.info.max_dropped_translation_m =
            std::max(out_.info.max_dropped_translation_m, delta.norm() * std::abs(options_.scale));
      }
    }
    const Eigen::Vector3f root_m = (root_position * options_.scale).cast<float>();
    out_.clip.root_positions.push_back(root_m);
    return root_m.allFinite();  // false when a value overflows a float in metres
  }

 private:
  const RawHierarchy& h_;
  const BvhReadOptions& options_;
  BvhClip& out_;
  bool absolute_ = false;
  int fold_ = -1;
  std::vector<Eigen::Vector3d> rest_;  // file units
};

}  // namespace

Result<BvhClip> parse_bvh(std::string_view text, const std::string& name, const BvhReadOptions& options) {
  if (text.size() > options.max_bytes) {
    return make_error(name + ": absurd size: " + std::to_string(text.size()) + " bytes is over the cap of " +
                      std::to_string(options.max_bytes));
  }
  if (!std::isfinite(options.scale) || options.scale <= 0) return make_error(name + ": scale must be positive");
  Lexer lex(text, name);
  Result<RawHierarchy> hierarchy = detail::parse_hierarchy(lex);
  if (!hierarchy) return hierarchy.error();
  Result<MotionHeader> header = parse_motion_header(lex);
  if (!header) return header.error();
  if (Status st = check_sizes(lex, *hierarchy, *header, options); !st) return st.error();

  BvhClip out;
  out.info.channel_count = hierarchy->value_count;
  out.info.frame_time_s = header->frame_time_s;
  out.clip.fps = rate_from_frame_time(header->frame_time_s);
  const auto frames = static_cast<std::size_t>(header->frames);
  out.clip.root_positions.reserve(frames);
  out.clip.local_rotations.reserve(frames * hierarchy->joints.size());
  Converter converter(*hierarchy, options, out);
  std::vector<double> values(static_cast<std::size_t>(hierarchy->value_count));
  for (long long f = 0; f < header->frames; ++f) {
    if (Status st = read_frame_line(lex, f, values); !st) return st.error();
    if (f == 0) converter.first_frame(values);
    if (!converter.add_frame(values)) {
      return lex.error(lex.line() - 1, "frame " + std::to_string(f) + ": root position out of range");
    }
  }
  // Real exporters sometimes write one line more than "Frames:" says (Boxing_Toes.bvh); that
  // one is counted, not read. More than that is a header that disagrees with its data (a take
  // claiming 10 frames over 1237 rows): refused, naming both numbers, rather than cut silently.
  while (!lex.at_end()) {
    const Token extra = lex.rest_of_line();
    if (extra.text.find_first_not_of(" \t\r\f\v") != std::string_view::npos) ++out.info.ignored_frame_lines;
  }
  if (out.info.ignored_frame_lines > kToleratedExtraFrameLines)
    return make_error(name + ": Frames: says " + std::to_string(header->frames) + " but the file has " +
                      std::to_string(header->frames + out.info.ignored_frame_lines) + " frame lines");
  if (Status st = out.clip.skeleton.validate(); !st) return make_error(name + ": " + st.error().message);
  return out;
}

Result<BvhClip> read_bvh(const std::string& path, const BvhReadOptions& options) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > options.max_bytes) {
    return make_error(path + ": absurd size: " + std::to_string(size) + " bytes is over the cap of " +
                      std::to_string(options.max_bytes));
  }
  Result<std::string> text = read_file_text(path, options.max_bytes);
  if (!text) return text.error();
  return parse_bvh(*text, path, options);
}

}  // namespace kiosk::capture
