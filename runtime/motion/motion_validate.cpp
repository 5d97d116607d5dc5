// The index checks MotionDatabase::open() runs after the container's own checks: every count,
// index, offset and bit width inside the motion sections, so accessors never read out of
// bounds. Each error names the blob, the section and the record.
#include <cmath>
#include <string>
#include <unordered_set>

#include "blob/strings.hpp"
#include "motion/motion_database.hpp"

namespace kiosk::motion {

namespace {

std::string at(std::size_t index) { return "record " + std::to_string(index) + ": "; }

bool finite3(const Float3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// An RMS joint distance per joint above this is no pose match at all: a threshold (and so a
// transition) beyond it is what a broken compiler writes, and its cost would swamp every other.
constexpr float kMaxThresholdM = 10.0f;
// What validate_features() reads of each frame (root, facing, fingertip, visitor root, state),
// reported to the open window.
constexpr std::size_t kFeatureBytesPerFrame = 3 * sizeof(Float3) + sizeof(float) + 1;
// A blend longer than ten seconds at 30 fps is no blend (mgc writes its window, 5-30 frames).
constexpr std::uint32_t kMaxBlendFrames = 300;

template <class T, std::size_t N>
bool all_zero(const T (&values)[N]) {
  for (const T& v : values)
    if (v != 0) return false;
  return true;
}

template <class T>
Status read_array(const blob::BlobView& view, std::uint32_t tag, std::span<const T>& out) {
  auto a = view.required_array<T>(tag);
  if (!a) return a.error();
  out = *a;
  return {};
}

template <class T>
Status expect_count(const blob::BlobView& view, std::uint32_t tag, std::span<const T> a, std::size_t n,
                    const char* what) {
  if (a.size() == n) return {};
  return view.section_error(tag,
                            std::to_string(a.size()) + " records, expected " + std::to_string(n) + " (" + what + ")");
}

}  // namespace

Status MotionDatabase::read_sections() {
  std::span<const MotionHeader> header;
  if (Status s = read_array(view_, kTagHeader, header); !s) return s;
  if (header.size() != 1) return view_.section_error(kTagHeader, "expected exactly one record");
  header_ = &header[0];
  const MotionHeader& h = *header_;
  if (h.format_version != kMotionFormatVersion)
    return view_.section_error(kTagHeader, "motion format version " + std::to_string(h.format_version) +
                                               ", this reader understands " + std::to_string(kMotionFormatVersion));
  if (!(h.fps > 0 && h.fps < 1000)) return view_.section_error(kTagHeader, "fps out of range");
  if (h.joint_count == 0 || h.joint_count > kMaxJoints)
    return view_.section_error(kTagHeader, "joint_count " + std::to_string(h.joint_count) + " out of range");
  if (h.state_count > kMaxStates) return view_.section_error(kTagHeader, "too many states");
  if (!(std::isfinite(h.board_width_m) && std::isfinite(h.board_height_m) && std::isfinite(h.board_lower_edge_m)))
    return view_.section_error(kTagHeader, "board size is not finite");
  if (!(h.board_width_m > 0 && h.board_height_m > 0))
    return view_.section_error(kTagHeader, "board size is not positive");
  if (!(h.max_fingertip_quantisation_error_m >= 0 && std::isfinite(h.max_fingertip_quantisation_error_m)))
    return view_.section_error(kTagHeader, "fingertip quantisation error is negative or not finite");
  if (!all_zero(h.reserved)) return view_.section_error(kTagHeader, "reserved fields are not zero");
  // Each section in turn, so the error names the one that is wrong (re-reading them all as
  // bytes named the first whose element count is not its byte count: SKEL, for any problem).
  std::span<const char> meta;
  Status s = read_array(view_, kTagStrings, strings_);
  if (s) s = read_array(view_, kTagSkeleton, joints_);
  if (s) s = read_array(view_, kTagJointQuant, quant_);
  if (s) s = read_array(view_, kTagFrames, frames_);
  if (s) s = read_array(view_, kTagGuideRoot, guide_root_world_m_);
  if (s) s = read_array(view_, kTagGuideFacing, guide_facing_rad_);
  if (s) s = read_array(view_, kTagFingertip, fingertip_board_m_);
  if (s) s = read_array(view_, kTagVisitorRoot, visitor_root_world_m_);
  if (s) s = read_array(view_, kTagFrameState, frame_states_);
  if (s) s = read_array(view_, kTagFrameFlags, frame_flags_);
  if (s) s = read_array(view_, kTagTakes, takes_);
  if (s) s = read_array(view_, kTagStates, states_);
  if (s) s = read_array(view_, kTagStateNodes, state_nodes_);
  if (s) s = read_array(view_, kTagGraphOffsets, graph_offsets_);
  if (s) s = read_array(view_, kTagGraphEdges, edges_);
  if (s) s = read_array(view_, kTagMetadata, meta);
  if (!s) return s;
  if (auto bad = blob::first_invalid_utf8(strings_))
    return view_.section_error(kTagStrings, "byte " + std::to_string(*bad) + " is not UTF-8 (names must be UTF-8)");
  auto alignments = view_.array<TransitionAlignment>(kTagGraphAlignment);  // optional section
  if (!alignments) return alignments.error();
  alignments_ = *alignments;
  if (!meta.empty()) {
    if (meta.back() != '\0') return view_.section_error(kTagMetadata, "not NUL-terminated");
    metadata_ = std::string_view(meta.data(), meta.size() - 1);
  }
  return {};
}

Status MotionDatabase::validate_skeleton() {
  if (Status s = expect_count(view_, kTagSkeleton, joints_, header_->joint_count, "MHDR joint_count"); !s) return s;
  const std::size_t n = joints_.size();
  skeleton_ = Skeleton{};
  skeleton_.names.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const JointRecord& j = joints_[i];
    auto name = blob::string_at(strings_, j.name_offset);
    if (!name) return view_.section_error(kTagSkeleton, at(i) + "name offset outside STRS");
    const bool parent_ok = i == 0 ? j.parent == -1 : (j.parent >= 0 && static_cast<std::size_t>(j.parent) < i);
    if (!parent_ok)
      return view_.section_error(kTagSkeleton, at(i) + "parent " + std::to_string(j.parent) + " does not precede it");
    skeleton_.names.emplace_back(*name);
    skeleton_.parents.push_back(j.parent);
    skeleton_.rest_offsets.emplace_back(j.rest_offset_m[0], j.rest_offset_m[1], j.rest_offset_m[2]);
    skeleton_.is_end_site.push_back((j.flags & kJointEndSite) != 0);
  }
  if (Status s = skeleton_.validate(); !s) return view_.section_error(kTagSkeleton, s.error().message);
  if (header_->fingertip_joint < 0 || static_cast<std::size_t>(header_->fingertip_joint) >= n)
    return view_.section_error(
        kTagHeader, "fingertip joint " + std::to_string(header_->fingertip_joint) + " is not in the skeleton");
  return {};
}

Status MotionDatabase::validate_quantisation() {
  if (Status s = expect_count(view_, kTagJointQuant, quant_, header_->joint_count, "MHDR joint_count"); !s) return s;
  std::uint64_t bit = 0;
  for (std::size_t i = 0; i < quant_.size(); ++i) {
    const JointQuant& q = quant_[i];
    if (q.index_bits != 0 && q.index_bits != 2)
      return view_.section_error(kTagJointQuant, at(i) + "index_bits not 0 or 2");
    if (q.fixed_index > 3) return view_.section_error(kTagJointQuant, at(i) + "fixed_index > 3");
    if (!all_zero(q.reserved)) return view_.section_error(kTagJointQuant, at(i) + "reserved bytes are not zero");
    if (q.bit_offset != bit)
      return view_.section_error(kTagJointQuant, at(i) + "bit_offset does not follow the previous joint");
    bit += q.index_bits;
    for (int c = 0; c < 3; ++c) {
      if (q.component_bits[c] > kMaxComponentBits)
        return view_.section_error(kTagJointQuant, at(i) + "component wider than 24 bits");
      bit += q.component_bits[c];
    }
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(q.lo[k][c]) || !std::isfinite(q.step[k][c]) || std::fabs(q.lo[k][c]) > 2.0f ||
            std::fabs(q.step[k][c]) > 2.0f)
          return view_.section_error(kTagJointQuant, at(i) + "range out of bounds");
  }
  if (bit != header_->frame_bits)
    return view_.section_error(kTagJointQuant, "joints use " + std::to_string(bit) + " bits, MHDR says " +
                                                   std::to_string(header_->frame_bits));
  if (header_->frame_stride_bytes != (bit + 7) / 8)
    return view_.section_error(kTagHeader, "frame_stride_bytes disagrees with frame_bits");
  const std::uint64_t need = std::uint64_t{header_->frame_count} * header_->frame_stride_bytes + kFramePaddingBytes;
  if (frames_.size() != need)
    return view_.section_error(kTagFrames, std::to_string(frames_.size()) + " bytes, expected " + std::to_string(need));
  return {};
}

Status MotionDatabase::validate_features() {
  const std::size_t n = header_->frame_count;
  Status s = expect_count(view_, kTagGuideRoot, guide_root_world_m_, n, "frames");
  if (s) s = expect_count(view_, kTagGuideFacing, guide_facing_rad_, n, "frames");
  if (s) s = expect_count(view_, kTagFingertip, fingertip_board_m_, n, "frames");
  if (s) s = expect_count(view_, kTagVisitorRoot, visitor_root_world_m_, n, "frames");
  if (s) s = expect_count(view_, kTagFrameState, frame_states_, n, "frames");
  if (s) s = expect_count(view_, kTagFrameFlags, frame_flags_, n, "frames");
  if (!s) return s;
  for (std::size_t f = 0; f < n; ++f) {
    if (!finite3(guide_root_world_m_[f])) return view_.section_error(kTagGuideRoot, at(f) + "not finite");
    if (!std::isfinite(guide_facing_rad_[f])) return view_.section_error(kTagGuideFacing, at(f) + "not finite");
    if (!finite3(fingertip_board_m_[f])) return view_.section_error(kTagFingertip, at(f) + "not finite");
    if (!finite3(visitor_root_world_m_[f])) return view_.section_error(kTagVisitorRoot, at(f) + "not finite");
    if (frame_states_[f] >= header_->state_count)
      return view_.section_error(kTagFrameState, at(f) + "state " + std::to_string(frame_states_[f]) + " out of range");
    advance(open_window_, kFeatureBytesPerFrame);
  }
  for (std::size_t f = 0; f < n; ++f) {
    if ((frame_flags_[f] & kFrameHasNext) &&
        (f + 1 >= n || frame_states_[f + 1] != frame_states_[f] || !(frame_flags_[f + 1] & kFrameInGraph) ||
         !(frame_flags_[f] & kFrameInGraph)))
      return view_.section_error(kTagFrameFlags, at(f) + "has-next flag without a next frame in the same graph");
    advance(open_window_, 2);
  }
  return {};
}

Status MotionDatabase::validate_takes() {
  if (Status s = expect_count(view_, kTagTakes, takes_, header_->take_count, "MHDR take_count"); !s) return s;
  std::uint64_t next = 0;
  for (std::size_t i = 0; i < takes_.size(); ++i) {
    const TakeRecord& t = takes_[i];
    if (!blob::string_at(strings_, t.name_offset))
      return view_.section_error(kTagTakes, at(i) + "name offset outside STRS");
    if (t.first_frame != next || t.frame_count == 0)
      return view_.section_error(kTagTakes, at(i) + "runs must be non-empty, contiguous and in order");
    next += t.frame_count;
    if (next > header_->frame_count) return view_.section_error(kTagTakes, at(i) + "runs past the last frame");
    const std::uint32_t last = t.first_frame + t.frame_count - 1;
    if (frame_flags_[last] & kFrameHasNext)
      return view_.section_error(kTagFrameFlags, at(last) + "has-next across a take boundary");
  }
  if (next != header_->frame_count) return view_.section_error(kTagTakes, "runs do not cover every frame");
  return {};
}

Status MotionDatabase::validate_states() {
  if (Status s = expect_count(view_, kTagStates, states_, header_->state_count, "MHDR state_count"); !s) return s;
  if (header_->explain_state < -1 || header_->explain_state >= static_cast<std::int32_t>(header_->state_count))
    return view_.section_error(kTagHeader, "explain state out of range");
  std::unordered_set<std::string_view> names;
  std::uint64_t nodes_total = 0;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const StateRecord& s = states_[i];
    auto name = blob::string_at(strings_, s.name_offset);
    if (!name) return view_.section_error(kTagStates, at(i) + "name offset outside STRS");
    if (!names.insert(*name).second) return view_.section_error(kTagStates, at(i) + "duplicate state name");
    if (!(std::isfinite(s.threshold_m) && s.threshold_m >= 0 && s.threshold_m <= kMaxThresholdM))
      return view_.section_error(kTagStates, at(i) + "threshold " + std::to_string(s.threshold_m) +
                                                 " m is negative, not finite or over " +
                                                 std::to_string(kMaxThresholdM) + " m");
    if (std::uint64_t{s.node_offset} + s.node_count > state_nodes_.size() || s.node_offset != nodes_total)
      return view_.section_error(kTagStates, at(i) + "node range outside SNOD or not in order");
    nodes_total += s.node_count;
    std::int64_t previous = -1;
    for (std::uint32_t k = s.node_offset; k < s.node_offset + s.node_count; ++k) {
      const std::uint32_t f = state_nodes_[k];
      if (f >= header_->frame_count || static_cast<std::int64_t>(f) <= previous || frame_states_[f] != i ||
          !(frame_flags_[f] & kFrameInGraph))
        return view_.section_error(kTagStateNodes, at(k) + "frame " + std::to_string(f) +
                                                       " is not an ascending in-graph frame of state " +
                                                       std::string(*name));
      previous = f;
      advance(open_window_, sizeof(std::uint32_t) + 2);
    }
  }
  if (nodes_total != state_nodes_.size()) return view_.section_error(kTagStateNodes, "records not owned by any state");
  std::uint64_t in_graph = 0;
  for (std::uint8_t flags : frame_flags_) in_graph += (flags & kFrameInGraph) ? 1 : 0;
  advance(open_window_, frame_flags_.size());
  if (in_graph != nodes_total) return view_.section_error(kTagFrameFlags, "in-graph flags disagree with SNOD");
  return {};
}

Status MotionDatabase::validate_graph() {
  const std::size_t n = header_->frame_count;
  if (Status s = expect_count(view_, kTagGraphOffsets, graph_offsets_, n + 1, "frames + 1"); !s) return s;
  if (Status s = expect_count(view_, kTagGraphEdges, edges_, header_->edge_count, "MHDR edge_count"); !s) return s;
  if (graph_offsets_[0] != 0 || graph_offsets_[n] != edges_.size())
    return view_.section_error(kTagGraphOffsets, "offsets must start at 0 and end at the edge count");
  if (!alignments_.empty()) {
    if (Status s = expect_count(view_, kTagGraphAlignment, alignments_, edges_.size(), "GEDG records"); !s) return s;
    for (std::size_t k = 0; k < alignments_.size(); ++k) {
      const TransitionAlignment& a = alignments_[k];
      if (!std::isfinite(a.yaw_rad) || !std::isfinite(a.offset_m[0]) || !std::isfinite(a.offset_m[1]))
        return view_.section_error(kTagGraphAlignment, at(k) + "not finite");
      advance(open_window_, sizeof(TransitionAlignment));
    }
  }
  for (std::size_t f = 0; f < n; ++f) {
    const std::uint32_t b = graph_offsets_[f], e = graph_offsets_[f + 1];
    if (e < b) return view_.section_error(kTagGraphOffsets, at(f) + "offsets decrease");
    if (e > b && !(frame_flags_[f] & kFrameInGraph))
      return view_.section_error(kTagGraphOffsets, at(f) + "transitions out of a frame outside the graph");
    for (std::uint32_t k = b; k < e; ++k) {
      const TransitionRecord& t = edges_[k];
      if (t.to_frame >= n || frame_states_[t.to_frame] != frame_states_[f] ||
          !(frame_flags_[t.to_frame] & kFrameInGraph))
        return view_.section_error(kTagGraphEdges, at(k) + "target frame " + std::to_string(t.to_frame) +
                                                       " is not an in-graph frame of the same state");
      // The compiler keeps only transitions under their state's threshold: a distance over it
      // (or negative: a negative cost makes the graph search relabel frames forever) is refused.
      const float threshold_m = states_[frame_states_[f]].threshold_m;
      if (!std::isfinite(t.distance_m) || t.distance_m < 0 || t.distance_m > threshold_m)
        return view_.section_error(kTagGraphEdges, at(k) + "distance " + std::to_string(t.distance_m) +
                                                       " m is negative, not finite or over its state's threshold " +
                                                       std::to_string(threshold_m) + " m");
      if (t.blend_frames == 0 || t.blend_frames > kMaxBlendFrames)
        return view_.section_error(kTagGraphEdges, at(k) + "blend of " + std::to_string(t.blend_frames) +
                                                       " frames (1.." + std::to_string(kMaxBlendFrames) + ")");
      if ((t.flags & ~std::uint16_t{kTransitionAligned}) != 0)
        return view_.section_error(kTagGraphEdges, at(k) + "unknown flag bits");
      advance(open_window_, sizeof(TransitionRecord) + 2);
    }
    advance(open_window_, sizeof(std::uint32_t) + 2);
  }
  return {};
}

}  // namespace kiosk::motion
