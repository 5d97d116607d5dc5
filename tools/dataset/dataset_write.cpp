// dataset.toml writer: the same schema the reader takes, in a fixed, commented layout.
#include <iomanip>
#include <sstream>

#include "core/file_io.hpp"
#include "dataset/dataset.hpp"

namespace kiosk::dataset {
namespace {

std::string quote(const std::string& s) {
  std::ostringstream os;
  os << '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        os << "\\\"";
        break;
      case '\\':
        os << "\\\\";
        break;
      case '\n':
        os << "\\n";
        break;
      case '\t':
        os << "\\t";
        break;
      default:
        if (c < 0x20) os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else os << c;
    }
  }
  os << '"';
  return os.str();
}

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  std::string s = os.str();
  // TOML floats need a fraction or exponent to stay floats.
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

std::string vec(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

void write_header(std::ostringstream& os, const Dataset& d) {
  os << "# Capture session description (schema: tools/dataset/README.md)\n"
     << "[dataset]\n"
     << "format_version = " << d.format_version << "\n"
     << "name = " << quote(d.name) << "\n";
  if (!d.description.empty()) os << "description = " << quote(d.description) << "\n";
  os << "fps = " << num(d.fps) << "\n"
     << "units = " << quote(d.units) << "\n";
  if (d.units == "custom") os << "metres_per_unit = " << num(d.metres_per_unit) << "\n";
  os << "up_axis = " << quote(d.up_axis == UpAxis::kY ? "y" : "z") << "\n\n";
}

void write_board(std::ostringstream& os, const Dataset& d) {
  const BoardPose& b = d.board;
  os << "# Where the wall map hangs, in capture coordinates (origin in file units).\n"
     << "[board]\n"
     << "origin = " << vec(b.origin_m / d.metres_per_unit) << "  # lower-left corner\n"
     << "u_axis = " << vec(b.u_axis) << "  # along the width, rightwards seen from the room\n"
     << "v_axis = " << vec(b.v_axis) << "  # up the board\n"
     << "width_m = " << num(b.width_m) << "\n"
     << "height_m = " << num(b.height_m) << "\n"
     << "lower_edge_m = " << num(b.lower_edge_m) << "\n\n";
}

void write_rest(std::ostringstream& os, const Dataset& d) {
  os << "[paths]\n"
     << "captures = " << quote(d.captures_dir) << "\n"
     << "annotations = " << quote(d.annotations_dir) << "\n\n"
     << "[skeleton]\n"
     << "fingertip = " << quote(d.fingertip) << "\n\n";
  if (!d.joints.empty()) {
    os << "[skeleton.joints]\n";
    for (const auto& [role, joint] : d.joints) os << role << " = " << quote(joint) << "\n";
    os << "\n";
  }
  os << "[states]\nnames = [";
  for (std::size_t i = 0; i < d.states.size(); ++i) os << (i ? ", " : "") << quote(d.states[i]);
  os << "]\n"
     << "explain = " << quote(d.explain_state) << "\n"
     << "track = " << quote(d.state_track) << "\n"
     << "contact_track = " << quote(d.contact_track) << "\n"
     << "contact_label = " << quote(d.contact_label) << "\n";
  if (!d.label_attribute.empty()) os << "label_attribute = " << quote(d.label_attribute) << "\n";
  for (const Take& t : d.takes) {
    os << "\n[[takes]]\nname = " << quote(t.name) << "\nguide = " << quote(t.guide) << "\n";
    if (!t.visitor.empty()) os << "visitor = " << quote(t.visitor) << "\n";
    if (!t.annotation.empty()) os << "annotation = " << quote(t.annotation) << "\n";
    if (!t.state.empty()) os << "state = " << quote(t.state) << "\n";
  }
}

}  // namespace

std::string format_dataset(const Dataset& d) {
  std::ostringstream os;
  write_header(os, d);
  write_board(os, d);
  write_rest(os, d);
  return os.str();
}

Status write_dataset(const std::string& path, const Dataset& dataset) {
  return write_file_atomic(path, format_dataset(dataset));
}

}  // namespace kiosk::dataset
