// MotionDatabase: opening (container check, then the motion sections) and the accessors.
// The per-section index checks are in motion_validate.cpp.
#include "motion/motion_database.hpp"

#include <bit>
#include <cassert>

#include "blob/strings.hpp"
#include "motion/rotation_codec.hpp"

namespace kiosk::motion {

static_assert(std::endian::native == std::endian::little, "motion.blob is read in place: little-endian only");

Result<MotionDatabase> MotionDatabase::open(std::span<const std::byte> bytes, const std::string& name,
                                            ResidentWindow* window) {
  auto view = blob::BlobView::open(bytes, name, kMotionKind, window);
  if (!view) return view.error();
  MotionDatabase db;
  db.view_ = std::move(*view);
  db.open_window_ = window;
  for (Status (MotionDatabase::*step)() :
       {&MotionDatabase::read_sections, &MotionDatabase::validate_skeleton, &MotionDatabase::validate_quantisation,
        &MotionDatabase::validate_features, &MotionDatabase::validate_takes, &MotionDatabase::validate_states,
        &MotionDatabase::validate_graph}) {
    if (Status s = (db.*step)(); !s) return s.error();
  }
  db.open_window_ = nullptr;
  return db;
}

Result<MotionDatabase> MotionDatabase::open_file(const std::string& path) {
  auto file = MappedFile::open(path);
  if (!file) return file.error();
  auto db = open(file->bytes(), path);
  if (!db) return db.error();
  db->file_ = std::move(*file);  // the mapping's address does not change with the move
  return db;
}

BoardSize MotionDatabase::board() const {
  return {header_->board_width_m, header_->board_height_m, header_->board_lower_edge_m};
}

std::optional<std::uint32_t> MotionDatabase::next_frame(std::uint32_t frame) const {
  if (frame_flags_[frame] & kFrameHasNext) return frame + 1;
  return std::nullopt;
}

std::span<const TransitionRecord> MotionDatabase::transitions(std::uint32_t frame) const {
  const std::uint32_t begin = graph_offsets_[frame];
  return edges_.subspan(begin, graph_offsets_[frame + 1] - begin);
}

StateView MotionDatabase::state(std::uint32_t index) const {
  const StateRecord& s = states_[index];
  StateView v;
  v.name = *blob::string_at(strings_, s.name_offset);  // checked when opening
  v.index = index;
  v.frame_count = s.frame_count;
  v.graph_frames = state_nodes_.subspan(s.node_offset, s.node_count);
  v.threshold_m = s.threshold_m;
  v.transition_count = s.transition_count;
  return v;
}

std::optional<StateView> MotionDatabase::find_state(std::string_view state_name) const {
  for (std::uint32_t i = 0; i < state_count(); ++i)
    if (state(i).name == state_name) return state(i);
  return std::nullopt;
}

std::optional<StateView> MotionDatabase::explain_state() const {
  if (header_->explain_state < 0) return std::nullopt;
  return state(static_cast<std::uint32_t>(header_->explain_state));
}

TakeView MotionDatabase::take(std::uint32_t index) const {
  const TakeRecord& t = takes_[index];
  return {*blob::string_at(strings_, t.name_offset), t.first_frame, t.frame_count, t.source_first_frame};
}

void MotionDatabase::decode_rotations(std::uint32_t frame, std::span<Eigen::Quaternionf> out) const {
  assert(frame < frame_count() && out.size() >= quant_.size());
  decode_frame_rotations(quant_, frames_.data(), header_->frame_stride_bytes, frame, out);
}

PoseView MotionDatabase::decode_pose(std::uint32_t frame, std::span<Eigen::Quaternionf> rotations_storage) const {
  decode_rotations(frame, rotations_storage);
  return PoseView{to_eigen(guide_root_world_m_[frame]),
                  rotations_storage.first(static_cast<std::size_t>(joint_count()))};
}

void MotionDatabase::decode_model_pose(std::uint32_t frame, std::span<Eigen::Quaternionf> scratch,
                                       std::span<Eigen::Vector3f> out_positions_world_m,
                                       std::span<Eigen::Quaternionf> out_rotations_world) const {
  const PoseView pose = decode_pose(frame, scratch);
  local_to_model(skeleton_, pose, out_positions_world_m, out_rotations_world);
}

}  // namespace kiosk::motion
