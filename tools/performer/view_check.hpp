// Issue 22's three view measures on a re-read capture, taken with runtime/eval's GuideView (the
// code tools/evaluate and the appliance's report use, so the capture and the product are judged
// alike). A capture stores no route, so the take's own touches stand in for it:
//   - route_occluded_share: each contact frame of the explain state, the share of that touch's
//     whole fingertip path on the wall (the leg or legs traced without lifting the finger) and of
//     the "you are here" and destination markers (the take's first touch point, and the touch
//     end farthest from it) that the body covers, the pointing forearm and hand excepted; per
//     take the mean over its contact frames, then median / p95 over takes (and over frames).
//   - facing_visitor_share: greet frames, and explain frames between the first and last touch
//     with the fingertip at least 15 cm off the board (the hand lifted: talking, or reaching and
//     stepping), in which the chest faces within 45° of the visitor's eyes and the head aims at
//     them (GuideView::faces, the visitor's eyes 1.55 m above their floor point as evaluate's).
//   - body_on_board_share: explain frames with a torso capsule over the board.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "dataset/dataset.hpp"
#include "eval/guide_view.hpp"
#include "performer/check.hpp"

namespace kiosk::performer {

class CaptureView {
 public:
  // The pointing elbow is the dataset's right_elbow role (none excepted when the role is missing).
  static Result<CaptureView> make(const dataset::Dataset& d, const Skeleton& skeleton);
  void add_take(const dataset::Dataset& d, const WorldTake& take);
  nlohmann::json report() const;

 private:
  explicit CaptureView(eval::GuideView view) : view_(std::move(view)) {}
  void add_touches(const WorldTake& w, const std::string& explain);
  eval::GuideView view_;
  std::vector<double> take_occluded_, frame_occluded_;
  long explain_frames_ = 0, on_board_frames_ = 0;
  long greet_frames_ = 0, greet_facing_ = 0, talk_frames_ = 0, talk_facing_ = 0;
};

}  // namespace kiosk::performer
