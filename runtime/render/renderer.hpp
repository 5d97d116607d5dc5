// kiosk::render::Renderer: one frame of what the projector throws on the wall. It is handed a
// current GLES 3.0 context (hal::Display makes one) and a framebuffer, and draws, in world
// metres warped by the board homography:
//   1. black (no light), or the map poster under everything (preview);
//   2. route layer: faint route, the leg revealed so far, markers, the glow at the fingertip;
//   3. the skinned mannequin (outline, fill, soft shading, rim light); over the board lighter or
//      as an outline, and the route layer again over it, when body_over_board says so;
//   4. UI layer: destination list and subtitles (EN + JA).
// Or, in test-pattern mode, the calibration pattern with the frame's overlays over it (route
// layer, then UI layer: guide-appliance --self-test's readings; none when the scene is empty).
// Frame-to-frame it does not allocate once every string it shows has been seen (prepare_text).
#pragma once

#include <GLES3/gl3.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "core/result.hpp"
#include "render/body_over_board.hpp"
#include "render/calibration_screen.hpp"
#include "render/character_renderer.hpp"
#include "render/character_stage.hpp"
#include "render/mannequin_mesh.hpp"
#include "render/overlay_batch.hpp"
#include "render/overlays.hpp"
#include "render/poster.hpp"
#include "render/projection.hpp"
#include "render/text.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render {

struct RendererConfig {
  BoardGeometry board;
  // Where the board's corners fall in the projector image; default_stage_calibration() when
  // the projector is perfectly aligned.
  ProjectorCalibration calibration = default_stage_calibration(BoardGeometry{}, 1920, 1080);
  std::string font_path = kDefaultFontPath;
  int font_face_index = 0;
  CharacterStyle character;
  BodyOverBoardStyle body_over_board;  // default: solid, the route under the body (today's look)
  OverlayStyle overlay_style;
  OverlayLayout layout = default_overlay_layout(BoardGeometry{});
  Rgba background{0, 0, 0, 1};  // black: the projector adds no light
};

struct RenderFrame {
  const CharacterPose* character = nullptr;  // null: no guide in this frame
  OverlayScene overlays;
  bool show_poster = false;
  bool test_pattern = false;  // the calibration pattern instead of the poster and the character
  // On-site calibration's screen instead of everything else (its check pattern goes through
  // the current calibration: set_calibration the candidate first).
  const CalibrationScreen* calibration = nullptr;
};

// The framebuffer to draw into and its size; the calibration's image is scaled to fill it.
struct RenderTarget {
  GLuint framebuffer = 0;
  int width_px = 0;
  int height_px = 0;
};

class Renderer {
 public:
  // `bind`: a standing pose to build the mannequin in when the skeleton's rest pose is not one.
  static Result<std::unique_ptr<Renderer>> create(const Skeleton& skeleton, const RendererConfig& config,
                                                  const BindPose* bind = nullptr);

  Status render(const RenderFrame& frame, const RenderTarget& target);

  // Replaces the calibration; a degenerate one is refused and the old one kept.
  Status set_calibration(const ProjectorCalibration& calibration);
  Status set_poster(std::span<const std::uint8_t> rgba, int width_px, int height_px);
  // From now on the guide is drawn as this compiled character (character_stage.hpp) instead of
  // the mannequin; the frames' poses stay the capture's (`capture`, the skeleton create() was
  // given; `capture_fingertip` its pointing end site). Refused, keeping the mannequin, when the
  // character cannot follow the capture.
  Status use_character(const character::CharacterView& character, const Skeleton& capture, int capture_fingertip);
  const CharacterStage* character_stage() const { return stage_.get(); }
  // Rasterises the glyphs of `utf8` now, so that drawing it later does not allocate.
  void prepare_text(std::string_view utf8);

  const Homography& homography() const { return homography_; }
  const ProjectorCalibration& calibration() const { return config_.calibration; }
  const MannequinMesh& mesh() const { return mesh_; }
  const RendererConfig& config() const { return config_; }

 private:
  Renderer() = default;
  Status init(const Skeleton& skeleton, const RendererConfig& config, const BindPose* bind);
  Status draw_character(const CharacterPose& pose, const glm::mat4& wall_to_clip);
  Status render_calibration(const CalibrationScreen& screen);

  RendererConfig config_;
  Homography homography_;
  MannequinMesh mesh_;
  CharacterRenderer character_;
  BodyOverBoard body_over_board_;          // built unless config_.body_over_board.plain()
  std::unique_ptr<CharacterStage> stage_;  // null: the mannequin
  OverlayBatch batch_;
  std::unique_ptr<TextRenderer> text_;
  PosterTexture poster_;
};

}  // namespace kiosk::render
