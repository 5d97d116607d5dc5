// The frame of a set nearest to a given frame by the player's pose distance,
//   |root_a − root_b| + 0.5 · |fingertip_a − fingertip_b|
// (where the guide stands, and where its hand is), without scanning the whole set: the frames
// are sorted by their root's x and searched outward from the query's until the x gap alone
// exceeds the best distance found. The frame found is a scan's (ties go to the lower frame).
// The scan over the explain state's 15k frames was ~80 µs of a route's first leg.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

class NearestPose {
 public:
  NearestPose() = default;
  NearestPose(const motion::MotionDatabase& db, std::span<const std::uint32_t> frames);

  bool empty() const { return frames_.empty(); }
  // The set's frame nearest to `frame` (0 for an empty set).
  std::uint32_t find(std::uint32_t frame) const;

  static float distance(const motion::MotionDatabase& db, std::uint32_t a, std::uint32_t b);

 private:
  const motion::MotionDatabase* db_ = nullptr;
  std::vector<float> x_;               // the frames' root x, ascending
  std::vector<std::uint32_t> frames_;  // in that order
  std::uint32_t lowest_ = 0;           // the set's lowest frame
};

}  // namespace kiosk::planner
