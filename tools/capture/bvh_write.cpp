// BVH export: the root gets OFFSET = its rest offset and 6 channels (position relative to that
// offset, then rotations in the chosen order); every other joint OFFSET = its rest offset and
// 3 rotation channels; end sites become End Site blocks. Joints are written depth first, so
// any skeleton whose parents precede their children can be written, whatever its joint order.
#include <cassert>
#include <cstdio>
#include <vector>

#include "capture/bvh.hpp"
#include "capture/euler.hpp"
#include "core/file_io.hpp"

namespace kiosk::capture {

namespace {

std::vector<std::vector<int>> children_of(const Skeleton& s) {
  std::vector<std::vector<int>> children(static_cast<std::size_t>(s.joint_count()));
  for (int i = 1; i < s.joint_count(); ++i) {
    children[static_cast<std::size_t>(s.parents[static_cast<std::size_t>(i)])].push_back(i);
  }
  return children;
}

class Writer {
 public:
  Writer(const Clip& clip, const BvhWriteOptions& options, RotationOrder order)
      : clip_(clip), options_(options), order_(order), children_(children_of(clip.skeleton)) {}

  std::string run() {
    out_ += "HIERARCHY\n";
    hierarchy();
    motion();
    return std::move(out_);
  }

 private:
  void number(double v) {
    char buf[64];
    if (v == 0) v = 0;  // no "-0.000000"
    std::snprintf(buf, sizeof buf, "%.*f", options_.decimals, v);
    out_ += buf;
  }

  void vector(const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) {
      out_ += ' ';
      number(v[a]);
    }
  }

  std::string rotation_channels() const {
    std::string s;
    for (int axis : order_.axes) s += std::string(" ") + char('X' + axis) + "rotation";
    return s;
  }

  // Depth first without recursion: a stack of (joint, next child to visit).
  void hierarchy() {
    std::vector<std::pair<int, std::size_t>> stack{{0, 0}};
    open(0, 0);
    while (!stack.empty()) {
      auto& [joint, next] = stack.back();
      const auto& kids = children_[static_cast<std::size_t>(joint)];
      if (next < kids.size()) {
        const int child = kids[next++];
        open(child, stack.size());
        stack.emplace_back(child, 0);
      } else {
        out_ += std::string(2 * (stack.size() - 1), ' ') + "}\n";
        stack.pop_back();
      }
    }
  }

  void open(int joint, std::size_t depth) {
    const Skeleton& s = clip_.skeleton;
    const auto j = static_cast<std::size_t>(joint);
    const std::string pad(2 * depth, ' ');
    if (s.is_end_site[j]) {
      out_ += pad + "End Site\n";
    } else {
      out_ += pad + (joint == 0 ? "ROOT " : "JOINT ") + s.names[j] + "\n";
      order_in_file_.push_back(joint);
    }
    out_ += pad + "{\n" + pad + "  OFFSET";
    vector(s.rest_offsets[j].cast<double>() * options_.units_per_metre);
    out_ += "\n";
    if (s.is_end_site[j]) return;
    out_ += pad + "  CHANNELS " + (joint == 0 ? "6 Xposition Yposition Zposition" : "3") + rotation_channels() + "\n";
  }

  void motion() {
    const auto joints = static_cast<std::size_t>(clip_.skeleton.joint_count());
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", 1.0 / clip_.fps);
    out_.reserve(out_.size() + static_cast<std::size_t>(clip_.frame_count()) * (joints + 1) * 3 *
                                   static_cast<std::size_t>(options_.decimals + 5));
    out_ += "MOTION\nFrames: " + std::to_string(clip_.frame_count()) + "\nFrame Time: " + buf + "\n";
    for (int f = 0; f < clip_.frame_count(); ++f) {
      const auto frame = static_cast<std::size_t>(f);
      const Eigen::Vector3d root = (clip_.root_positions[frame] - clip_.skeleton.rest_offsets[0]).cast<double>();
      vector(root * options_.units_per_metre);
      for (int joint : order_in_file_) {
        const Eigen::Quaterniond q =
            clip_.local_rotations[frame * joints + static_cast<std::size_t>(joint)].cast<double>();
        vector(quaternion_to_euler(order_, q));
      }
      out_ += "\n";
    }
  }

  const Clip& clip_;
  const BvhWriteOptions& options_;
  RotationOrder order_;
  std::vector<std::vector<int>> children_;
  std::vector<int> order_in_file_;  // joints with channels, in the order they were written
  std::string out_;
};

}  // namespace

std::string format_bvh(const Clip& clip, const BvhWriteOptions& options) {
  const std::optional<RotationOrder> order = parse_rotation_order(options.rotation_order);
  assert(order && "BvhWriteOptions::rotation_order must be a permutation of XYZ");
  assert(clip.skeleton.validate().ok());
  return Writer(clip, options, order.value_or(RotationOrder{})).run();
}

Status write_bvh(const std::string& path, const Clip& clip, const BvhWriteOptions& options) {
  if (!parse_rotation_order(options.rotation_order)) {
    return make_error(path + ": rotation order '" + options.rotation_order + "' is not a permutation of XYZ");
  }
  if (Status st = clip.skeleton.validate(); !st) return make_error(path + ": " + st.error().message);
  if (clip.skeleton.is_end_site[0]) return make_error(path + ": the root cannot be an end site");
  const std::size_t joints = static_cast<std::size_t>(clip.skeleton.joint_count());
  if (clip.local_rotations.size() != clip.root_positions.size() * joints || !(clip.fps > 0)) {
    return make_error(path + ": clip frames disagree with its skeleton or its rate");
  }
  return write_file_atomic(path, format_bvh(clip, options));
}

}  // namespace kiosk::capture
