// The sections of motion.blob (container: runtime/blob, DESIGN.md §4). Everything is a
// plain-old-data record, little-endian, indexed by frame; no pointers. tools/mgc writes them,
// MotionDatabase validates and reads them in place.
//
//   MHDR  MotionHeader × 1
//   STRS  char: the string table (joint, state, take names)
//   SKEL  JointRecord × joint_count          parents precede children, joint 0 the root
//   QJNT  JointQuant × joint_count           how each joint's rotation is packed in QFRM
//   QFRM  uint8: frame_count × frame_stride_bytes of packed rotations, + kFramePaddingBytes
//   GRTP  Float3 × frame_count               guide root position, world frame, metres
//   GFAC  float × frame_count                guide facing (yaw about +y, radians, atan2(x, z))
//   FTIP  Float3 × frame_count               fingertip in the board frame, metres
//   VRTP  Float3 × frame_count               visitor root position, world frame, metres
//   FSTA  uint8 × frame_count                state index
//   FFLG  uint8 × frame_count                FrameFlag bits
//   TAKE  TakeRecord × take_count            contiguous runs of frames from one source take
//   STAT  StateRecord × state_count
//   SNOD  uint32 frame indices: the frames in each state's graph (its SCC), ascending
//   GOFF  uint32 × (frame_count + 1)         CSR offsets of each frame's transitions into GEDG
//   GEDG  TransitionRecord × edge_count      jumps "after frame f play frame to_frame"
//   GALN  TransitionAlignment × edge_count   only with 2-D alignment (absent in board-frame data)
//   META  char: build metadata as JSON (source takes, parameters), NUL-terminated
//
// Frames: world frame of DESIGN.md §5 (x along the wall, y up, z into the room, metres). The
// board frame is (u, v, n): u = x, v = y - board_lower_edge_m, n = z (distance out of the wall).
#pragma once

#include <cstdint>

#include "blob/format.hpp"

namespace kiosk::motion {

using blob::fourcc;

inline constexpr std::uint32_t kMotionKind = fourcc("MOTN");
// Version of the section layout below; a reader refuses any other.
inline constexpr std::uint32_t kMotionFormatVersion = 1;

inline constexpr std::uint32_t kTagHeader = fourcc("MHDR");
inline constexpr std::uint32_t kTagStrings = fourcc("STRS");
inline constexpr std::uint32_t kTagSkeleton = fourcc("SKEL");
inline constexpr std::uint32_t kTagJointQuant = fourcc("QJNT");
inline constexpr std::uint32_t kTagFrames = fourcc("QFRM");
inline constexpr std::uint32_t kTagGuideRoot = fourcc("GRTP");
inline constexpr std::uint32_t kTagGuideFacing = fourcc("GFAC");
inline constexpr std::uint32_t kTagFingertip = fourcc("FTIP");
inline constexpr std::uint32_t kTagVisitorRoot = fourcc("VRTP");
inline constexpr std::uint32_t kTagFrameState = fourcc("FSTA");
inline constexpr std::uint32_t kTagFrameFlags = fourcc("FFLG");
inline constexpr std::uint32_t kTagTakes = fourcc("TAKE");
inline constexpr std::uint32_t kTagStates = fourcc("STAT");
inline constexpr std::uint32_t kTagStateNodes = fourcc("SNOD");
inline constexpr std::uint32_t kTagGraphOffsets = fourcc("GOFF");
inline constexpr std::uint32_t kTagGraphEdges = fourcc("GEDG");
inline constexpr std::uint32_t kTagGraphAlignment = fourcc("GALN");
inline constexpr std::uint32_t kTagMetadata = fourcc("META");

// Bytes after the last frame so the bit reader may always load 8 bytes.
inline constexpr std::uint32_t kFramePaddingBytes = 8;
// Largest bit width of one packed value (keeps a read inside one 64-bit load).
inline constexpr std::uint32_t kMaxComponentBits = 24;
inline constexpr std::uint32_t kMaxJoints = 1024;
inline constexpr std::uint32_t kMaxStates = 255;

struct Float3 {
  float x, y, z;
};
static_assert(sizeof(Float3) == 12);

struct MotionHeader {
  std::uint32_t format_version;  // kMotionFormatVersion
  std::uint32_t frame_count;
  std::uint32_t joint_count;
  std::uint32_t state_count;
  std::uint32_t take_count;
  std::uint32_t edge_count;
  std::int32_t fingertip_joint;  // index into SKEL
  std::int32_t explain_state;    // index into STAT, -1 when the data has none
  float fps;                     // frames per second (30 for the product's data)
  float board_width_m;           // the board the capture was made for (DESIGN.md §5)
  float board_height_m;
  float board_lower_edge_m;
  std::uint32_t frame_bits;                  // packed bits per frame in QFRM
  std::uint32_t frame_stride_bytes;          // ceil(frame_bits / 8)
  float max_fingertip_quantisation_error_m;  // measured by the compiler over every frame
  std::uint32_t window_frames;               // k of the windowed distance; the blend length
  std::uint32_t reserved[8];
};
static_assert(sizeof(MotionHeader) == 96);

enum JointFlag : std::uint32_t { kJointEndSite = 1u << 0 };

struct JointRecord {
  std::uint32_t name_offset;  // into STRS
  std::int32_t parent;        // -1 for joint 0, else < own index
  float rest_offset_m[3];     // in the parent's frame
  std::uint32_t flags;        // JointFlag
};
static_assert(sizeof(JointRecord) == 24);

// Smallest-three with range reduction: the rotation's largest-magnitude quaternion component
// (index in Eigen's coeffs() order x, y, z, w) is dropped and made positive; the other three,
// in ascending index order, are stored as unsigned integers of component_bits[c] bits:
// value = lo[index][c] + q * step[index][c]. index_bits is 0 (the index never changes over the
// data: fixed_index) or 2. Bit widths come from each joint's lever arm and its ranges, so a
// joint near the root gets more bits than a wrist, and a component that hardly moves few.
struct JointQuant {
  std::uint8_t index_bits;         // 0 or 2
  std::uint8_t fixed_index;        // used when index_bits == 0; < 4
  std::uint8_t component_bits[3];  // each <= kMaxComponentBits; 0 = constant lo
  std::uint8_t reserved[3];
  std::uint32_t bit_offset;  // of this joint inside a frame's bits
  float lo[4][3];
  float step[4][3];
};
static_assert(sizeof(JointQuant) == 108);

enum FrameFlag : std::uint8_t {
  kFrameContact = 1u << 0,  // fingertip on the board (contact track of the annotation)
  kFrameInGraph = 1u << 1,  // in its state's graph (the largest strongly connected component)
  kFrameHasNext = 1u << 2,  // frame + 1 follows it in the same take and state, both in graph
};

struct TakeRecord {
  std::uint32_t name_offset;  // into STRS
  std::uint32_t first_frame;  // runs are contiguous and cover all frames, in order
  std::uint32_t frame_count;
  std::uint32_t source_first_frame;  // index of first_frame in the source take at fps
};
static_assert(sizeof(TakeRecord) == 16);

struct StateRecord {
  std::uint32_t name_offset;  // into STRS
  std::uint32_t frame_count;  // frames with this state (in graph or not)
  std::uint32_t node_offset;  // first index into SNOD
  std::uint32_t node_count;   // frames in the graph
  float threshold_m;          // transition threshold used (RMS joint distance per joint)
  std::uint32_t transition_count;
};
static_assert(sizeof(StateRecord) == 24);

enum TransitionFlag : std::uint16_t { kTransitionAligned = 1u << 0 };

// A jump: after playing `from` (the CSR row), play `to_frame`, blending the continuation of
// `from` into `to_frame` over blend_frames.
struct TransitionRecord {
  std::uint32_t to_frame;
  std::uint16_t blend_frames;
  std::uint16_t flags;  // TransitionFlag
  float distance_m;     // RMS joint distance per joint over the window
};
static_assert(sizeof(TransitionRecord) == 12);

// With 2-D alignment (kTransitionAligned), the destination is first rotated about +y by
// yaw_rad and shifted by offset_m (x, z) onto the source. Parallel to GEDG.
struct TransitionAlignment {
  float yaw_rad;
  float offset_m[2];  // x, z
};
static_assert(sizeof(TransitionAlignment) == 12);

}  // namespace kiosk::motion
