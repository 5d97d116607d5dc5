// MotionDatabase: motion.blob opened in place. open() checks the container (sizes, hashes) and
// then every index inside the motion sections (joint parents, string offsets, state ids, graph
// edges, bit layout), so that afterwards no accessor can read out of bounds. Accessors return
// spans into the blob (zero copy); decoding a pose allocates nothing.
//
// Frames (DESIGN.md §5): world = x along the wall, y up, z into the room, metres. Board frame
// (u, v, n) = (x, y - board_lower_edge_m, z). Facing is the yaw of the guide's forward axis about
// +y, atan2(forward.x, forward.z): 0 faces into the room, ±pi faces the wall.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "blob/reader.hpp"
#include "core/file_io.hpp"
#include "core/resident_window.hpp"
#include "core/result.hpp"
#include "motion/motion_format.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::motion {

inline Eigen::Vector3f to_eigen(const Float3& p) { return {p.x, p.y, p.z}; }

struct BoardSize {
  float width_m = 0;
  float height_m = 0;
  float lower_edge_m = 0;  // height of the board's lower edge above the floor
};

// One annotated state's motion graph. Its nodes are frames; the edges out of a node are the
// natural successor (frame + 1, when the frame has kFrameHasNext) plus its transitions.
struct StateView {
  std::string_view name;
  std::uint32_t index = 0;
  std::uint32_t frame_count = 0;                // frames labelled with this state
  std::span<const std::uint32_t> graph_frames;  // the graph's nodes (its SCC), ascending
  float threshold_m = 0;                        // transition threshold the compiler used
  std::uint32_t transition_count = 0;
};

struct TakeView {
  std::string_view name;
  std::uint32_t first_frame = 0;
  std::uint32_t frame_count = 0;
  std::uint32_t source_first_frame = 0;
};

class MotionDatabase {
 public:
  MotionDatabase() = default;

  // `bytes` must outlive the database (and be at least 8-byte aligned, as a mapping is). With a
  // `window` (the installer's bounded residency), every check reports what it read to it; the
  // checks are the same with or without.
  static Result<MotionDatabase> open(std::span<const std::byte> bytes, const std::string& name,
                                     ResidentWindow* window = nullptr);
  // Maps the file and keeps the mapping.
  static Result<MotionDatabase> open_file(const std::string& path);

  const std::string& name() const { return view_.name(); }
  const blob::BlobHeader& blob_header() const { return view_.header(); }
  std::uint32_t frame_count() const { return header_->frame_count; }
  int joint_count() const { return skeleton_.joint_count(); }
  float fps() const { return header_->fps; }
  const Skeleton& skeleton() const { return skeleton_; }
  int fingertip_joint() const { return header_->fingertip_joint; }
  BoardSize board() const;
  std::uint32_t window_frames() const { return header_->window_frames; }
  float max_fingertip_quantisation_error_m() const { return header_->max_fingertip_quantisation_error_m; }
  std::string_view metadata_json() const { return metadata_; }

  // Per-frame features (one element per frame).
  std::span<const Float3> fingertip_board_m() const { return fingertip_board_m_; }
  std::span<const Float3> guide_root_world_m() const { return guide_root_world_m_; }
  std::span<const float> guide_facing_rad() const { return guide_facing_rad_; }
  std::span<const Float3> visitor_root_world_m() const { return visitor_root_world_m_; }
  std::span<const std::uint8_t> frame_states() const { return frame_states_; }
  std::span<const std::uint8_t> frame_flags() const { return frame_flags_; }
  bool in_contact(std::uint32_t frame) const { return frame_flags_[frame] & kFrameContact; }
  bool in_graph(std::uint32_t frame) const { return frame_flags_[frame] & kFrameInGraph; }
  // frame + 1 when it naturally follows `frame` in the graph, else nullopt.
  std::optional<std::uint32_t> next_frame(std::uint32_t frame) const;
  // The jumps out of `frame` (empty for frames outside every graph).
  std::span<const TransitionRecord> transitions(std::uint32_t frame) const;
  std::span<const TransitionRecord> all_transitions() const { return edges_; }
  // Index into all_transitions() of transitions(frame)[0].
  std::uint32_t first_transition(std::uint32_t frame) const { return graph_offsets_[frame]; }
  // Parallel to all_transitions() with 2-D alignment; empty for board-frame data (identity).
  std::span<const TransitionAlignment> transition_alignments() const { return alignments_; }

  std::uint32_t state_count() const { return static_cast<std::uint32_t>(states_.size()); }
  StateView state(std::uint32_t index) const;
  std::optional<StateView> find_state(std::string_view name) const;
  // The map-explanation state, when the data has one.
  std::optional<StateView> explain_state() const;

  std::uint32_t take_count() const { return static_cast<std::uint32_t>(takes_.size()); }
  TakeView take(std::uint32_t index) const;

  // Local joint rotations of `frame` (dequantised); out.size() >= joint_count(). No allocation.
  void decode_rotations(std::uint32_t frame, std::span<Eigen::Quaternionf> out) const;
  // Root position + decoded rotations as a pose (rotations written into `rotations_storage`).
  PoseView decode_pose(std::uint32_t frame, std::span<Eigen::Quaternionf> rotations_storage) const;
  // Decode + forward kinematics: model-space (world) joint positions and rotations. `scratch`
  // holds the local rotations; every span needs joint_count() elements.
  void decode_model_pose(std::uint32_t frame, std::span<Eigen::Quaternionf> scratch,
                         std::span<Eigen::Vector3f> out_positions_world_m,
                         std::span<Eigen::Quaternionf> out_rotations_world) const;

 private:
  Status read_sections();
  Status validate_skeleton();
  Status validate_quantisation();
  Status validate_features();
  Status validate_takes();
  Status validate_states();
  Status validate_graph();

  MappedFile file_;
  ResidentWindow* open_window_ = nullptr;  // only while open() validates
  blob::BlobView view_;
  const MotionHeader* header_ = nullptr;
  std::span<const char> strings_;
  std::span<const JointRecord> joints_;
  std::span<const JointQuant> quant_;
  std::span<const std::uint8_t> frames_;
  std::span<const Float3> guide_root_world_m_;
  std::span<const float> guide_facing_rad_;
  std::span<const Float3> fingertip_board_m_;
  std::span<const Float3> visitor_root_world_m_;
  std::span<const std::uint8_t> frame_states_;
  std::span<const std::uint8_t> frame_flags_;
  std::span<const TakeRecord> takes_;
  std::span<const StateRecord> states_;
  std::span<const std::uint32_t> state_nodes_;
  std::span<const std::uint32_t> graph_offsets_;
  std::span<const TransitionRecord> edges_;
  std::span<const TransitionAlignment> alignments_;
  std::string_view metadata_;
  Skeleton skeleton_;
};

}  // namespace kiosk::motion
