// motion.blob sections from the compiler's results; the report.
#include "mgc/blob_layout.hpp"

#include <algorithm>
#include <array>

#include "blob/strings.hpp"
#include "blob/writer.hpp"
#include "motion/motion_format.hpp"

namespace kiosk::mgc {

namespace {

using namespace kiosk::motion;

Float3 f3(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// Per frame: the in-graph and has-next flags from the pruned state graphs, contact from the set.
std::vector<std::uint8_t> frame_flags(const LayoutInputs& in) {
  const MotionSet& set = in.set;
  std::vector<std::uint8_t> flags(set.frame_count(), 0);
  for (std::uint32_t f = 0; f < set.frame_count(); ++f)
    if (set.contact[f]) flags[f] |= kFrameContact;
  for (const StateResult& s : in.states)
    for (std::size_t i = 0; i < s.frames.size(); ++i)
      if (s.graph.in_graph[i]) flags[s.frames[i]] |= kFrameInGraph;
  for (const Run& run : set.runs)
    for (std::uint32_t f = run.first_frame; f + 1 < run.first_frame + run.frame_count; ++f)
      if ((flags[f] & kFrameInGraph) && (flags[f + 1] & kFrameInGraph)) flags[f] |= kFrameHasNext;
  return flags;
}

struct Graph {
  std::vector<std::uint32_t> offsets;
  std::vector<TransitionRecord> edges;
  std::vector<TransitionAlignment> alignments;
};

Graph global_graph(const LayoutInputs& in) {
  const std::uint32_t n = in.set.frame_count();
  struct Edge {
    std::uint32_t from;
    TransitionRecord record;
    TransitionAlignment alignment;
  };
  std::vector<Edge> all;
  for (const StateResult& s : in.states)
    for (const Transition& t : s.graph.kept) {
      TransitionRecord r{};
      r.to_frame = s.frames[t.to];
      r.blend_frames = static_cast<std::uint16_t>(std::max(1, in.options.distance.window_frames));
      r.flags = in.options.distance.align_2d ? kTransitionAligned : 0;
      r.distance_m = t.rms_m;
      all.push_back({s.frames[t.from], r, {t.yaw_rad, {t.offset_x_m, t.offset_z_m}}});
    }
  std::stable_sort(all.begin(), all.end(), [](const Edge& a, const Edge& b) { return a.from < b.from; });
  Graph g;
  g.offsets.assign(n + 1, 0);
  for (const Edge& e : all) ++g.offsets[e.from + 1];
  for (std::uint32_t f = 0; f < n; ++f) g.offsets[f + 1] += g.offsets[f];
  for (const Edge& e : all) {
    g.edges.push_back(e.record);
    if (in.options.distance.align_2d) g.alignments.push_back(e.alignment);
  }
  return g;
}

std::string metadata_json(const LayoutInputs& in) {
  const CompileOptions& o = in.options;
  nlohmann::json m;
  m["compiler"] = "mgc";
  m["source"] = o.metadata_note;
  m["takes"] = in.set.source_takes;
  m["fps"] = in.set.fps;
  m["window_frames"] = o.distance.window_frames;
  m["min_jump_frames"] = o.distance.min_jump_frames > 0 ? o.distance.min_jump_frames : o.distance.window_frames;
  m["align_2d"] = o.distance.align_2d;
  m["threshold_m"] = o.threshold.threshold_m;
  m["threshold_quantile"] = o.threshold.quantile;
  m["joint_weights"] = o.joint_weights;
  m["quantisation_tolerance_m"] = in.packed.tolerance_m;
  return m.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::array<std::uint8_t, 16> build_id(const std::string& text, std::size_t frames) {
  std::array<std::uint8_t, 16> id{};
  std::uint64_t h1 = 1469598103934665603ull, h2 = 0x9e3779b97f4a7c15ull ^ frames;  // FNV-1a, two seeds
  for (unsigned char c : text) {
    h1 = (h1 ^ c) * 1099511628211ull;
    h2 = (h2 ^ c) * 1099511628211ull;
  }
  for (int i = 0; i < 8; ++i)
    id[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h1 >> (8 * i)),
    id[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>(h2 >> (8 * i));
  return id;
}

}  // namespace

std::uint64_t raw_float_bytes(const MotionSet& set) {
  return std::uint64_t{set.frame_count()} * (12 + 16 * static_cast<std::uint64_t>(set.joint_count()));
}

Result<std::vector<std::byte>> lay_out_blob(const LayoutInputs& in) {
  const MotionSet& set = in.set;
  const auto joints = static_cast<std::size_t>(set.joint_count());
  blob::StringTableBuilder strings;
  std::vector<JointRecord> skel;
  for (std::size_t j = 0; j < joints; ++j) {
    const Eigen::Vector3f& o = set.skeleton.rest_offsets[j];
    skel.push_back({strings.add(set.skeleton.names[j]),
                    set.skeleton.parents[j],
                    {o.x(), o.y(), o.z()},
                    set.skeleton.is_end_site[j] ? std::uint32_t{kJointEndSite} : 0u});
  }
  std::vector<Float3> root, tip, visitor;
  const Eigen::Vector3f board_origin(0, set.board_lower_edge_m, 0);
  const auto tip_joint = static_cast<std::size_t>(set.fingertip_joint);
  for (std::uint32_t f = 0; f < set.frame_count(); ++f) {
    root.push_back(f3(set.root_world_m[f]));
    tip.push_back(f3(in.positions[f * joints + tip_joint] - board_origin));
    visitor.push_back(f3(set.visitor_world_m[f]));
  }
  std::vector<TakeRecord> takes;
  for (const Run& r : set.runs)
    takes.push_back({strings.add(r.take), r.first_frame, r.frame_count, r.source_first_frame});
  std::vector<StateRecord> states;
  std::vector<std::uint32_t> nodes;
  for (const StateResult& s : in.states) {
    StateRecord rec{strings.add(s.name),
                    static_cast<std::uint32_t>(s.frames.size()),
                    static_cast<std::uint32_t>(nodes.size()),
                    s.graph.kept_frames,
                    static_cast<float>(s.graph.threshold_m),
                    static_cast<std::uint32_t>(s.graph.kept.size())};
    for (std::size_t i = 0; i < s.frames.size(); ++i)
      if (s.graph.in_graph[i]) nodes.push_back(s.frames[i]);
    states.push_back(rec);
  }
  const Graph graph = global_graph(in);
  MotionHeader h{};
  h.format_version = kMotionFormatVersion;
  h.frame_count = set.frame_count();
  h.joint_count = static_cast<std::uint32_t>(joints);
  h.state_count = static_cast<std::uint32_t>(states.size());
  h.take_count = static_cast<std::uint32_t>(takes.size());
  h.edge_count = static_cast<std::uint32_t>(graph.edges.size());
  h.fingertip_joint = set.fingertip_joint;
  h.explain_state = set.explain_state;
  h.fps = static_cast<float>(set.fps);
  h.board_width_m = set.board_width_m;
  h.board_height_m = set.board_height_m;
  h.board_lower_edge_m = set.board_lower_edge_m;
  h.frame_bits = in.packed.frame_bits;
  h.frame_stride_bytes = in.packed.stride_bytes;
  h.max_fingertip_quantisation_error_m = static_cast<float>(in.packed.max_fingertip_error_m);
  h.window_frames = static_cast<std::uint32_t>(in.options.distance.window_frames);
  std::string meta = metadata_json(in);
  std::vector<char> meta_bytes(meta.begin(), meta.end());
  meta_bytes.push_back('\0');

  blob::BlobWriter w(kMotionKind);
  w.set_content_version(in.options.content_version);
  const auto id = build_id(meta, set.frame_count());
  w.set_build_id(std::span<const std::uint8_t, 16>(id));
  w.add_array(kTagHeader, std::vector<MotionHeader>{h});
  w.add_array(kTagStrings, strings.bytes());
  w.add_array(kTagSkeleton, skel);
  w.add_array(kTagJointQuant, in.packed.joints);
  w.add_array(kTagFrames, in.packed.bytes);
  w.add_array(kTagGuideRoot, root);
  w.add_array(kTagGuideFacing, in.facing_rad);
  w.add_array(kTagFingertip, tip);
  w.add_array(kTagVisitorRoot, visitor);
  w.add_array(kTagFrameState, set.state);
  w.add_array(kTagFrameFlags, frame_flags(in));
  w.add_array(kTagTakes, takes);
  w.add_array(kTagStates, states);
  w.add_array(kTagStateNodes, nodes);
  w.add_array(kTagGraphOffsets, graph.offsets);
  w.add_array(kTagGraphEdges, graph.edges);
  if (in.options.distance.align_2d) w.add_array(kTagGraphAlignment, graph.alignments);
  w.add_array(kTagMetadata, meta_bytes);
  return w.finish();
}

nlohmann::json build_report(const LayoutInputs& in, std::size_t blob_bytes) {
  nlohmann::json r;
  r["frames_total"] = in.set.frame_count();
  r["joints"] = in.set.joint_count();
  r["dropped_unlabelled_frames"] = in.set.dropped_unlabelled_frames;
  nlohmann::json states = nlohmann::json::object();
  for (const StateResult& s : in.states) {
    nlohmann::json removed = nlohmann::json::array();
    // Removed frames, as runs of consecutive frames (first 20).
    for (std::size_t i = 0; i < s.frames.size() && removed.size() < 20; ++i) {
      if (s.graph.in_graph[i]) continue;
      std::size_t e = i;
      while (e + 1 < s.frames.size() && !s.graph.in_graph[e + 1] && s.frames[e + 1] == s.frames[e] + 1) ++e;
      removed.push_back({{"first_frame", s.frames[i]}, {"last_frame", s.frames[e]}});
      i = e;
    }
    states[s.name] = {{"frames", s.frames.size()},
                      {"transitions", s.graph.kept.size()},
                      {"transitions_before_pruning", s.graph.transitions.size()},
                      {"candidates", s.graph.candidate_count},
                      {"threshold_m", s.graph.threshold_m},
                      {"scc_frames", s.graph.kept_frames},
                      {"removed_frames", s.frames.size() - s.graph.kept_frames},
                      {"removed_runs", removed},
                      {"distance_seconds", s.distance_seconds},
                      {"pairs_evaluated", s.pairs}};
  }
  r["states"] = states;
  r["blob_bytes"] = blob_bytes;
  r["raw_float_bytes"] = raw_float_bytes(in.set);
  r["blob_to_raw_ratio"] = double(blob_bytes) / double(std::max<std::uint64_t>(1, raw_float_bytes(in.set)));
  r["frame_bits"] = in.packed.frame_bits;
  r["max_fingertip_quantisation_error_mm"] = in.packed.max_fingertip_error_m * 1000.0;
  r["max_joint_quantisation_error_mm"] = in.packed.max_joint_error_m * 1000.0;
  r["window_frames"] = in.options.distance.window_frames;
  r["align_2d"] = in.options.distance.align_2d;
  return r;
}

}  // namespace kiosk::mgc
