// dataset.toml: the description of one capture session (the performer's synthetic one or a
// real one). It names the takes and their files (guide BVH, visitor track, annotation), the
// units and up axis of the capture, its frame rate, where the wall map hangs in capture
// coordinates (the board pose), the fingertip end site, which annotated states exist and
// which one is the map explanation. The schema is documented in tools/dataset/README.md.
//
// The board pose maps capture coordinates to the product's world frame (DESIGN.md §5):
// metres, x right along the wall, y up, z out of the wall into the room, the board's
// lower-left corner at (0, lower_edge_m, 0).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk::dataset {

inline constexpr int kFormatVersion = 1;

enum class UpAxis { kY, kZ };

struct BoardPose {
  Eigen::Vector3d origin_m{0, 0, 0};  // board lower-left corner, capture frame, metres
  Eigen::Vector3d u_axis{1, 0, 0};    // unit: along the board's width (rightwards seen from the room)
  Eigen::Vector3d v_axis{0, 1, 0};    // unit: up the board
  double width_m = 1.2;
  double height_m = 0.9;
  double lower_edge_m = 0.9;  // height of the board's lower edge above the floor

  Eigen::Vector3d normal() const { return u_axis.cross(v_axis); }  // into the room
  // Rotation taking capture-frame directions to world directions (rows u, v, n).
  Eigen::Matrix3d capture_to_world_rotation() const;
  // Capture point (metres) -> world point (metres).
  Eigen::Vector3d capture_to_world(const Eigen::Vector3d& p_capture_m) const;
  // World point -> capture point (metres); the inverse of capture_to_world.
  Eigen::Vector3d world_to_capture(const Eigen::Vector3d& p_world_m) const;
};

struct Take {
  std::string name;
  // As written in dataset.toml (relative to the folders below, or absolute).
  std::string guide;       // BVH of the guide
  std::string visitor;     // visitor track: BVH (root) or CSV; may be empty
  std::string annotation;  // Anvil .anvil or CSV; may be empty when `state` is set
  std::string state;       // whole-take state, used when there is no annotation
  // Resolved paths (folder + file) the loaders open.
  std::string guide_path;
  std::string visitor_path;
  std::string annotation_path;
};

struct Dataset {
  std::string source;  // the file (or name) it was read from, for messages
  std::string name;
  std::string description;
  int format_version = kFormatVersion;
  double fps = 30.0;             // the rate frames are counted at (BVH frame time must agree)
  std::string units = "m";       // "m", "cm", "mm", "in" or "custom"
  double metres_per_unit = 1.0;  // file units -> metres
  UpAxis up_axis = UpAxis::kY;
  BoardPose board;

  // Folders the take files are relative to (as written, and resolved).
  std::string captures_dir = ".";
  std::string annotations_dir = ".";
  std::string captures_dir_resolved;
  std::string annotations_dir_resolved;

  std::string fingertip;                      // joint / end-site name of the pointing tip
  std::map<std::string, std::string> joints;  // role -> joint name (see README), optional

  std::vector<std::string> states;        // annotated state labels
  std::string explain_state = "explain";  // the map-explanation state
  std::string state_track = "states";     // annotation track holding the states
  std::string contact_track = "contact";  // track of fingertip-on-board phases (optional)
  std::string contact_label = "touch";
  std::string label_attribute;  // Anvil attribute holding labels ("" = first)

  std::vector<Take> takes;

  const Take* find_take(std::string_view take_name) const;
  // The joint name for a role, or "" when the dataset does not map it.
  std::string joint_for(std::string_view role) const;
};

struct LoadOptions {
  std::string captures_root;  // when set, replaces [paths] captures (e.g. a realdata folder)
  bool require_files = true;  // every named file must exist
};

// Reads and validates dataset.toml. Errors name the file and the key, e.g.
// "data/capture/dataset.toml: board.u_axis: expected 3 numbers".
Result<Dataset> load_dataset(const std::string& path, const LoadOptions& options = {});
// Same from text; `name` stands for the file in messages, `base_dir` resolves relative paths.
Result<Dataset> parse_dataset(std::string_view text, const std::string& name, const std::string& base_dir,
                              const LoadOptions& options = {});

// Writes a dataset back as TOML (the performer writes its dataset.toml with this).
std::string format_dataset(const Dataset& dataset);
Status write_dataset(const std::string& path, const Dataset& dataset);

// Metres per unit for a unit name ("m", "cm", "mm", "in"), or 0 when unknown.
double metres_per_unit_for(std::string_view units);

}  // namespace kiosk::dataset
