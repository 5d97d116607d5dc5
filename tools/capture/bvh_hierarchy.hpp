// Internal to the BVH reader: the HIERARCHY part as written in the file, before conversion.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "capture/bvh_lexer.hpp"
#include "core/result.hpp"

namespace kiosk::capture::detail {

enum class Channel : std::uint8_t { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct RawJoint {
  std::string name;  // for end sites "<parent>_end" (made unique)
  int parent = -1;   // index into RawHierarchy::joints
  bool end_site = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // file units
  std::vector<Channel> channels;                     // file order
  int first_value = 0;                               // index of its first channel on a frame line
  int line = 0;                                      // where it was declared
};

struct RawHierarchy {
  std::vector<RawJoint> joints;  // file order: parents precede children
  int value_count = 0;           // channels over all joints = values per frame line
};

inline constexpr int kMaxJoints = 10000;

// Parses from "HIERARCHY" up to the closing brace of the root; the lexer is then positioned
// just after it.
Result<RawHierarchy> parse_hierarchy(Lexer& lexer);

const char* channel_name(Channel channel);
bool is_position(Channel channel);
int channel_axis(Channel channel);  // 0 = x, 1 = y, 2 = z

}  // namespace kiosk::capture::detail
