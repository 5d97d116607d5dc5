// Loading one take of a dataset through the project's importers: the guide BVH (scaled to
// metres, still in capture coordinates), the visitor track (BVH root or CSV) and the
// annotation (Anvil or CSV), plus per-frame state and contact labels at any frame rate.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "capture/annotation.hpp"
#include "capture/bvh.hpp"
#include "core/result.hpp"
#include "dataset/dataset.hpp"

namespace kiosk::dataset {

// The visitor's root over time, capture frame, metres. CSV columns (header line required):
//   time_s,x,y,z,facing_x,facing_y,facing_z      (x, y, z in the dataset's file units)
// A BVH visitor gives its root position and the root's +z axis as facing.
struct VisitorTrack {
  std::vector<double> times_s;
  std::vector<Eigen::Vector3d> positions_m;
  std::vector<Eigen::Vector3d> facing;  // unit vectors
  bool empty() const { return times_s.empty(); }
  // Linear interpolation, clamped at the ends; (0,0,0) when empty.
  Eigen::Vector3d position_at(double t_s) const;
};

Result<VisitorTrack> read_visitor_csv(const std::string& path, double metres_per_unit);
Result<VisitorTrack> parse_visitor_csv(std::string_view text, const std::string& name, double metres_per_unit);
Result<VisitorTrack> read_visitor_track(const std::string& path, double metres_per_unit);

struct TakeData {
  const Take* take = nullptr;
  capture::BvhClip guide;          // capture frame, metres
  VisitorTrack visitor;            // empty when the take has none
  capture::Annotation annotation;  // a single "states" track of the whole take when `state` set
};

// Loads take `index`; checks the BVH frame rate against dataset.fps (within 1 %) and that the
// state track exists and uses only the dataset's states.
Result<TakeData> load_take(const Dataset& dataset, int index);

// Label of each frame (frame f at time f / fps) on `track`, "" where no element covers it.
std::vector<std::string> labels_per_frame(const capture::Annotation& annotation, const std::string& track, double fps,
                                          int frame_count);

}  // namespace kiosk::dataset
