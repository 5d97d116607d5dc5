// The guide drawn as a compiled character instead of the mannequin: each frame the capture's
// pose (CharacterPose, the planner's world pose) is retargeted onto the character
// (character/retarget.hpp: its own bone lengths, the fingertip fitted onto the capture's by the
// arm IK, the eyes turned to the gaze target), the mouth opens by CharacterPose::mouth_open
// through the "aa" preset, and it blinks on its own clock (character/blink.hpp, advanced 1/30 s
// per frame drawn: the loop's fixed period). Buffers are sized at create; draw() allocates
// nothing.
#pragma once

#include <memory>
#include <vector>

#include "character/character_view.hpp"
#include "character/retarget.hpp"
#include "core/result.hpp"
#include "render/character_renderer.hpp"
#include "render/skinned_character_renderer.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render {

class CharacterStage {
 public:
  // Needs a current GLES 3.0 context. The view's bytes need not outlive create().
  static Result<std::unique_ptr<CharacterStage>> create(const character::CharacterView& character,
                                                        const Skeleton& capture, int capture_fingertip);

  Status draw(const CharacterPose& capture_pose, const glm::mat4& wall_to_clip, bool mirrored,
              const CharacterStyle& style);

  // The last frame's retargeted pose and fingertip (tests, evaluation).
  const character::RetargetOutput& last() const { return out_; }
  const character::Retargeter& retargeter() const { return retarget_; }
  int triangle_count() const { return renderer_.triangle_count(); }

 private:
  CharacterStage(character::Retargeter r) : retarget_(std::move(r)) {}

  character::Retargeter retarget_;
  SkinnedCharacterRenderer renderer_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<Eigen::Quaternionf> rotations_;
  character::RetargetOutput out_;
  long frames_ = 0;
};

}  // namespace kiosk::render
