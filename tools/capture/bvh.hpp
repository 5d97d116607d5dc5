// BVH (Biovision Hierarchy) import and export: the capture format of every guide take.
//
// read_bvh() parses HIERARCHY (ROOT, JOINT, End Site, OFFSET, CHANNELS with 3 or 6 channels in
// any order) and MOTION (Frames, Frame Time, the values), with a unit scale to metres, and
// converts each frame to root position + local quaternions. Every error names the file and the
// line. write_bvh() writes a Clip back; read -> write -> read gives the same poses.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "skeleton/clip.hpp"

namespace kiosk::capture {

// How the position channels of a non-root joint combine with its OFFSET. Exporters disagree:
// MotionBuilder-style files (e.g. the Bandai-Namco clips) write values that already include the
// OFFSET; others write a displacement added to it.
enum class JointPositionMode { kDetect, kAbsolute, kAddToOffset };

struct BvhReadOptions {
  double scale = 1.0;  // file units -> metres (CMU files in inches*: 0.056444)
  JointPositionMode joint_positions = JointPositionMode::kDetect;
  std::size_t max_bytes = std::size_t(1) << 30;   // refuse absurd files before allocating
  std::size_t max_values = std::size_t(1) << 27;  // frames x channels, checked before allocating
};

struct BvhInfo {
  int channel_count = 0;  // values per frame line
  JointPositionMode joint_positions_used = JointPositionMode::kAddToOffset;
  // Per skeleton joint (end sites included, with ""), e.g. "Xposition Yposition Zposition
  // Zrotation Xrotation Yrotation".
  std::vector<std::string> channels;
  double frame_time_s = 0;  // as written; Clip::fps is its inverse, rounded to a
                            // whole number when within 0.01 % of one
  // Non-root translations: the clip keeps one rest offset per joint (the effective translation
  // at frame 0). When the root has a single child with position channels, that child's motion
  // is folded into the root position (exact for it and its subtree) and it is named here.
  std::string folded_joint;
  double max_dropped_translation_m = 0;  // largest per-frame translation change dropped
  int ignored_frame_lines = 0;           // non-blank lines after the last of "Frames:" frames
};

struct BvhClip {
  Clip clip;
  BvhInfo info;
};

Result<BvhClip> read_bvh(const std::string& path, const BvhReadOptions& options = {});
// Same, from text in memory; `name` stands for the file in errors (used by tests and fuzzing).
Result<BvhClip> parse_bvh(std::string_view text, const std::string& name, const BvhReadOptions& options = {});

struct BvhWriteOptions {
  double units_per_metre = 1.0;        // 100 writes centimetres
  std::string rotation_order = "ZXY";  // any permutation of XYZ
  int decimals = 6;
};

// The root gets 6 channels, every other joint 3 rotation channels, end sites become End Site.
std::string format_bvh(const Clip& clip, const BvhWriteOptions& options = {});
Status write_bvh(const std::string& path, const Clip& clip, const BvhWriteOptions& options = {});

}  // namespace kiosk::capture
