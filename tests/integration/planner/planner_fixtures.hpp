// What the planner's tests on the default content share: the visitor they stand for and a player.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "default_content.hpp"
#include "planner/guide_player.hpp"

namespace kiosk::planner::testing_support {

inline const Eigen::Vector3f kVisitor(0.6f, 0.0f, 1.5f);

inline std::unique_ptr<GuidePlayer> make_player(Variant variant) {
  PlayerSettings settings;
  settings.variant = variant;
  return GuidePlayer::create(kiosk::testing::default_content().motion, settings).value();
}

}  // namespace kiosk::planner::testing_support
