#include "render/character_stage.hpp"

#include "character/blink.hpp"

namespace kiosk::render {

Result<std::unique_ptr<CharacterStage>> CharacterStage::create(const character::CharacterView& character,
                                                               const Skeleton& capture, int capture_fingertip) {
  auto retarget = character::Retargeter::create(character, capture, capture_fingertip);
  if (!retarget) return retarget.error();
  std::unique_ptr<CharacterStage> stage(new CharacterStage(std::move(*retarget)));
  if (Status s = stage->renderer_.init(character); !s) return s.error();
  const auto n = static_cast<std::size_t>(stage->retarget_.joint_count());
  stage->positions_.assign(n, Eigen::Vector3f::Zero());
  stage->rotations_.assign(n, Eigen::Quaternionf::Identity());
  stage->out_.positions_world = stage->positions_;
  stage->out_.rotations_world = stage->rotations_;
  return stage;
}

Status CharacterStage::draw(const CharacterPose& pose, const glm::mat4& wall_to_clip, bool mirrored,
                            const CharacterStyle& style) {
  character::RetargetInput in;
  in.capture_positions_world = pose.joint_positions_world;
  in.capture_rotations_world = pose.joint_rotations_world;
  in.gaze_target_world = pose.gaze_target_world;
  retarget_.run(in, out_);
  const float blink = character::blink_weight(static_cast<double>(frames_++) / 30.0);
  return renderer_.draw({positions_, rotations_, pose.mouth_open, blink}, wall_to_clip, mirrored, style);
}

}  // namespace kiosk::render
