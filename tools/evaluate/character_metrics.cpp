#include "character_metrics.hpp"

#include "metrics.hpp"

namespace kiosk::evaluate {

CharacterMetrics::CharacterMetrics(character::Retargeter retargeter)
    : retarget_(std::move(retargeter)),
      positions_(static_cast<std::size_t>(retarget_.joint_count())),
      rotations_(positions_.size()) {}

void CharacterMetrics::add_tick(const planner::GuidePlayer& player, const planner::RouteExplanation& route) {
  const auto& out = player.output();
  character::RetargetOutput r{positions_, rotations_};
  retarget_.run({out.model_positions_m, out.model_rotations, &out.gaze_target_world_m, true}, r);
  if (out.phase != planner::Phase::kTrace || out.leg < 0) return;
  fingertip_error_mm_.push_back(planner::fingertip_distance_m(route, out.leg, r.fingertip_world) * 1000.0);
  fit_error_mm_.push_back(r.fingertip_error_m * 1000.0);
}

nlohmann::json CharacterMetrics::report() const {
  auto table = [](const std::vector<double>& v) {
    const Percentiles p = percentiles(v);
    return nlohmann::json{{"median", p.median}, {"p95", p.p95}, {"p99", p.p99}, {"max", p.max}};
  };
  return {{"fingertip_error_mm", table(fingertip_error_mm_)},
          {"fit_error_mm", table(fit_error_mm_)},
          {"trace_ticks", fingertip_error_mm_.size()},
          {"hip_height_scale", retarget_.hip_height_scale()}};
}

}  // namespace kiosk::evaluate
