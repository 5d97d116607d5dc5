// dataset.toml reader and writer, on the one checked TOML reader (runtime/config).
#include "dataset/dataset.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "config/toml_reader.hpp"
#include "core/file_io.hpp"

namespace kiosk::dataset {
namespace {

namespace fs = std::filesystem;

// The dataset's readers over the one checked TOML reader (runtime/config): the first error,
// as "<file>:<line>: <key>: <problem>", and every table's keys checked against what it may
// have.
struct Reader {
  Reader(const toml::table& root, const std::string& file) : root(&root), toml(root, file) {}

  const toml::table* root;
  config::TomlReader toml;

  // An error at `key` (a dotted path from the root, e.g. "takes[2].guide"): its line when it
  // is there, else the line of the nearest table above it that is.
  bool fail(const std::string& key, const std::string& what) {
    const toml::node* at = root->at_path(key).node();
    for (std::string up = key; !at && !up.empty();) {
      const std::size_t cut = up.find_last_of(".[");
      up = cut == std::string::npos ? "" : up.substr(0, cut);
      at = up.empty() ? root : root->at_path(up).node();
    }
    toml.fail(at, key, what);
    return false;
  }
  bool only_keys(const toml::table& t, const std::string& prefix, std::initializer_list<std::string_view> allowed) {
    return toml.only_keys(t, prefix, allowed);
  }
  bool string(const toml::table& t, const std::string& prefix, const char* key, std::string& out, bool required) {
    return toml.string_in(t, prefix, key, out, required);
  }
  bool number(const toml::table& t, const std::string& prefix, const char* key, double& out, bool required) {
    return toml.number_in(t, prefix, key, out, required);
  }

  bool vec3(const toml::table& t, const std::string& prefix, const char* key, Eigen::Vector3d& out, bool required) {
    const toml::node* n = t.get(key);
    if (!n) return required ? toml.refuse(t, prefix + key, "missing") : true;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) return toml.refuse(*n, prefix + key, "must be 3 numbers");
    for (int i = 0; i < 3; ++i) {
      auto v = (*a)[static_cast<std::size_t>(i)].value<double>();
      if (!v || !std::isfinite(*v)) return toml.refuse(*n, prefix + key, "must be 3 numbers");
      out[i] = *v;
    }
    return true;
  }

  bool strings(const toml::table& t, const std::string& prefix, const char* key, std::vector<std::string>& out,
               bool required) {
    const toml::node* n = t.get(key);
    if (!n) return required ? toml.refuse(t, prefix + key, "missing") : true;
    const toml::array* a = n->as_array();
    if (!a) return toml.refuse(*n, prefix + key, "must be an array of strings");
    out.clear();
    for (const auto& e : *a) {
      if (!e.is_string()) return toml.refuse(e, prefix + key, "must be an array of strings");
      out.push_back(e.as_string()->get());
    }
    return true;
  }

  const toml::table* table(const toml::table& t, const char* key, bool required) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) toml.refuse(t, key, "missing table [" + std::string(key) + "]");
      return nullptr;
    }
    if (!n->is_table()) {
      toml.refuse(*n, key, "must be a table");
      return nullptr;
    }
    return n->as_table();
  }
};

std::string resolve(const std::string& dir, const std::string& file) {
  if (file.empty()) return "";
  fs::path p(file);
  if (p.is_absolute()) return p.string();
  return (fs::path(dir) / p).lexically_normal().string();
}

bool read_header(Reader& r, const toml::table& root, Dataset& d) {
  const toml::table* t = r.table(root, "dataset", true);
  if (!t) return false;
  if (!r.only_keys(*t, "dataset.",
                   {"format_version", "name", "description", "fps", "up_axis", "units", "metres_per_unit"}))
    return false;
  double version = kFormatVersion;
  if (!r.number(*t, "dataset.", "format_version", version, true)) return false;
  if (version != kFormatVersion)
    return r.fail("dataset.format_version", "unsupported version " + std::to_string(version) + " (this reader knows " +
                                                std::to_string(kFormatVersion) + ")");
  d.format_version = static_cast<int>(version);
  if (!r.string(*t, "dataset.", "name", d.name, true)) return false;
  if (!r.string(*t, "dataset.", "description", d.description, false)) return false;
  if (!r.number(*t, "dataset.", "fps", d.fps, true)) return false;
  if (d.fps <= 0 || d.fps > 10000) return r.fail("dataset.fps", "must be in (0, 10000]");
  std::string up = "y";
  if (!r.string(*t, "dataset.", "up_axis", up, true)) return false;
  if (up == "y" || up == "Y") d.up_axis = UpAxis::kY;
  else if (up == "z" || up == "Z") d.up_axis = UpAxis::kZ;
  else return r.fail("dataset.up_axis", "expected \"y\" or \"z\", got \"" + up + "\"");
  if (!r.string(*t, "dataset.", "units", d.units, true)) return false;
  double mpu = metres_per_unit_for(d.units);
  if (d.units == "custom") {
    if (!r.number(*t, "dataset.", "metres_per_unit", mpu, true)) return false;
  } else if (mpu == 0) {
    return r.fail("dataset.units", "unknown unit \"" + d.units + "\" (m, cm, mm, in or custom)");
  } else if (t->get("metres_per_unit")) {
    return r.fail("dataset.metres_per_unit", "only with units = \"custom\"");
  }
  if (!(mpu > 0) || mpu > 1000) return r.fail("dataset.metres_per_unit", "must be in (0, 1000]");
  d.metres_per_unit = mpu;
  return true;
}

bool read_board(Reader& r, const toml::table& root, Dataset& d) {
  const toml::table* t = r.table(root, "board", true);
  if (!t) return false;
  if (!r.only_keys(*t, "board.", {"origin", "u_axis", "v_axis", "width_m", "height_m", "lower_edge_m"})) return false;
  BoardPose& b = d.board;
  Eigen::Vector3d origin_units;
  if (!r.vec3(*t, "board.", "origin", origin_units, true)) return false;
  if (!r.vec3(*t, "board.", "u_axis", b.u_axis, true)) return false;
  if (!r.vec3(*t, "board.", "v_axis", b.v_axis, true)) return false;
  if (!r.number(*t, "board.", "width_m", b.width_m, true)) return false;
  if (!r.number(*t, "board.", "height_m", b.height_m, true)) return false;
  if (b.width_m <= 0 || b.height_m <= 0) return r.fail("board.width_m", "size must be positive");
  if (b.u_axis.norm() < 1e-9) return r.fail("board.u_axis", "zero vector");
  if (b.v_axis.norm() < 1e-9) return r.fail("board.v_axis", "zero vector");
  b.u_axis.normalize();
  b.v_axis.normalize();
  if (std::abs(b.u_axis.dot(b.v_axis)) > 0.01) return r.fail("board.v_axis", "must be perpendicular to board.u_axis");
  b.origin_m = origin_units * d.metres_per_unit;
  const Eigen::Vector3d up = d.up_axis == UpAxis::kY ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, 0, 1);
  b.lower_edge_m = b.origin_m.dot(up);  // floor at 0 along the up axis unless told otherwise
  return r.number(*t, "board.", "lower_edge_m", b.lower_edge_m, false);
}

bool read_paths(Reader& r, const toml::table& root, const std::string& base_dir, const LoadOptions& options,
                Dataset& d) {
  if (const toml::table* t = r.table(root, "paths", false)) {
    if (!r.only_keys(*t, "paths.", {"captures", "annotations"})) return false;
    if (!r.string(*t, "paths.", "captures", d.captures_dir, false)) return false;
    if (!r.string(*t, "paths.", "annotations", d.annotations_dir, false)) return false;
  } else if (!r.toml.ok()) {
    return false;
  }
  d.captures_dir_resolved = options.captures_root.empty() ? resolve(base_dir, d.captures_dir) : options.captures_root;
  d.annotations_dir_resolved = resolve(base_dir, d.annotations_dir);
  return true;
}

bool read_skeleton(Reader& r, const toml::table& root, Dataset& d) {
  const toml::table* t = r.table(root, "skeleton", true);
  if (!t) return false;
  if (!r.only_keys(*t, "skeleton.", {"fingertip", "joints"})) return false;
  if (!r.string(*t, "skeleton.", "fingertip", d.fingertip, true)) return false;
  if (d.fingertip.empty()) return r.fail("skeleton.fingertip", "empty");
  const toml::node* j = t->get("joints");
  if (!j) return true;
  if (!j->is_table()) return r.fail("skeleton.joints", "expected a table of role = \"joint\"");
  for (const auto& [key, value] : *j->as_table()) {
    const std::string role(key.str());
    if (!value.is_string()) return r.fail("skeleton.joints." + role, "expected a string");
    d.joints[role] = value.as_string()->get();
  }
  return true;
}

bool read_states(Reader& r, const toml::table& root, Dataset& d) {
  const toml::table* t = r.table(root, "states", true);
  if (!t) return false;
  if (!r.only_keys(*t, "states.", {"names", "explain", "track", "contact_track", "contact_label", "label_attribute"}))
    return false;
  if (!r.strings(*t, "states.", "names", d.states, true)) return false;
  if (d.states.empty()) return r.fail("states.names", "no states");
  std::set<std::string> seen;
  for (const auto& s : d.states) {
    if (s.empty()) return r.fail("states.names", "empty state name");
    if (!seen.insert(s).second) return r.fail("states.names", "duplicate state \"" + s + "\"");
  }
  if (!r.string(*t, "states.", "explain", d.explain_state, true)) return false;
  if (!seen.count(d.explain_state))
    return r.fail("states.explain", "\"" + d.explain_state + "\" is not in states.names");
  if (!r.string(*t, "states.", "track", d.state_track, false)) return false;
  if (!r.string(*t, "states.", "contact_track", d.contact_track, false)) return false;
  if (!r.string(*t, "states.", "contact_label", d.contact_label, false)) return false;
  return r.string(*t, "states.", "label_attribute", d.label_attribute, false);
}

bool check_file(Reader& r, const std::string& key, const std::string& path, const LoadOptions& options) {
  if (path.empty() || !options.require_files) return true;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return r.fail(key, "file not found: " + path);
  return true;
}

bool read_take(Reader& r, const toml::table& t, std::size_t index, const LoadOptions& options, Dataset& d) {
  const std::string prefix = "takes[" + std::to_string(index) + "].";
  Take take;
  if (!r.only_keys(t, prefix, {"name", "guide", "visitor", "annotation", "state"})) return false;
  if (!r.string(t, prefix, "name", take.name, true)) return false;
  if (take.name.empty()) return r.fail(prefix + "name", "empty");
  if (!r.string(t, prefix, "guide", take.guide, true)) return false;
  if (take.guide.empty()) return r.fail(prefix + "guide", "empty");
  if (!r.string(t, prefix, "visitor", take.visitor, false)) return false;
  if (!r.string(t, prefix, "annotation", take.annotation, false)) return false;
  if (!r.string(t, prefix, "state", take.state, false)) return false;
  if (take.annotation.empty() && take.state.empty())
    return r.fail(prefix + "annotation", "a take needs an annotation file or a whole-take state");
  if (!take.state.empty() && std::find(d.states.begin(), d.states.end(), take.state) == d.states.end())
    return r.fail(prefix + "state", "\"" + take.state + "\" is not in states.names");
  take.guide_path = resolve(d.captures_dir_resolved, take.guide);
  take.visitor_path = resolve(d.captures_dir_resolved, take.visitor);
  take.annotation_path = resolve(d.annotations_dir_resolved, take.annotation);
  if (!check_file(r, prefix + "guide", take.guide_path, options)) return false;
  if (!check_file(r, prefix + "visitor", take.visitor_path, options)) return false;
  if (!check_file(r, prefix + "annotation", take.annotation_path, options)) return false;
  if (d.find_take(take.name)) return r.fail(prefix + "name", "duplicate take \"" + take.name + "\"");
  d.takes.push_back(std::move(take));
  return true;
}

bool read_takes(Reader& r, const toml::table& root, const LoadOptions& options, Dataset& d) {
  const toml::node* n = root.get("takes");
  if (!n) return r.fail("takes", "missing (an array of [[takes]] tables)");
  const toml::array* a = n->as_array();
  if (!a || a->empty()) return r.fail("takes", "expected a non-empty array of [[takes]] tables");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (!t) return r.fail("takes[" + std::to_string(i) + "]", "expected a table");
    if (!read_take(r, *t, i, options, d)) return false;
  }
  return true;
}

}  // namespace

Eigen::Matrix3d BoardPose::capture_to_world_rotation() const {
  Eigen::Matrix3d m;
  m.row(0) = u_axis.transpose();
  m.row(1) = v_axis.transpose();
  m.row(2) = normal().transpose();
  return m;
}

Eigen::Vector3d BoardPose::capture_to_world(const Eigen::Vector3d& p_capture_m) const {
  Eigen::Vector3d w = capture_to_world_rotation() * (p_capture_m - origin_m);
  w.y() += lower_edge_m;
  return w;
}

Eigen::Vector3d BoardPose::world_to_capture(const Eigen::Vector3d& p_world_m) const {
  Eigen::Vector3d w = p_world_m;
  w.y() -= lower_edge_m;
  return capture_to_world_rotation().transpose() * w + origin_m;
}

const Take* Dataset::find_take(std::string_view take_name) const {
  for (const auto& t : takes)
    if (t.name == take_name) return &t;
  return nullptr;
}

std::string Dataset::joint_for(std::string_view role) const {
  auto it = joints.find(std::string(role));
  return it == joints.end() ? std::string() : it->second;
}

double metres_per_unit_for(std::string_view units) {
  if (units == "m") return 1.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  if (units == "in") return 0.0254;
  return 0.0;
}

Result<Dataset> parse_dataset(std::string_view text, const std::string& name, const std::string& base_dir,
                              const LoadOptions& options) {
  auto parsed = config::parse_toml(text, name);
  if (!parsed) return parsed.error();
  const toml::table& root = *parsed;
  Reader r(root, name);
  Dataset d;
  d.source = name;
  const bool ok = r.only_keys(root, "", {"dataset", "board", "paths", "skeleton", "states", "takes"}) &&
                  read_header(r, root, d) && read_board(r, root, d) && read_paths(r, root, base_dir, options, d) &&
                  read_skeleton(r, root, d) && read_states(r, root, d) && read_takes(r, root, options, d);
  if (!ok) return r.toml.error();
  return d;
}

Result<Dataset> load_dataset(const std::string& path, const LoadOptions& options) {
  auto text = read_file_text(path, kMaxTextFileBytes);
  if (!text) return text.error();
  const std::string base = fs::path(path).parent_path().string();
  return parse_dataset(*text, path, base.empty() ? "." : base, options);
}

}  // namespace kiosk::dataset
