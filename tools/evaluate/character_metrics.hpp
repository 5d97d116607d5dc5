// evaluate --character C.blob: the same fingertip table for a compiled character. Every tick the
// variant's pose is retargeted onto the character (runtime/character/retarget.hpp: its own
// bone lengths, the fingertip IK on its own arm onto the capture's corrected fingertip), and
// on the trace ticks the character's fingertip is measured against the route like the
// capture's (fingertip_error_mm), with how far it is from the capture's (fit_error_mm).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "character/retarget.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::evaluate {

class CharacterMetrics {
 public:
  explicit CharacterMetrics(character::Retargeter retargeter);
  void add_tick(const planner::GuidePlayer& player, const planner::RouteExplanation& route);
  nlohmann::json report() const;

 private:
  character::Retargeter retarget_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<Eigen::Quaternionf> rotations_;
  std::vector<double> fingertip_error_mm_, fit_error_mm_;
};

}  // namespace kiosk::evaluate
