// The Guide: the behaviour of the kiosk over visits, independent of the board it runs on. It
// owns the state machine (what the guide is doing), the player (the motion: planner, pose,
// IK, gaze), the voice (the leg sentences on the speaker) and the scene (what the projector
// shows), over one Content, which it owns with everything derived from it (the button roles:
// the panel and the lamps). A hot swap of content replaces the whole Guide with one pointer
// exchange (guide_build.hpp). The destination being explained is held once, by the state
// machine; the others read it from there. What happens is told to a GuideObserver.
//
// A tick calls the stages in order (each is timed by the loop): decide (state), plan
// (planner), pose, speak (voice), then frame() for the renderer. Nothing here allocates in a
// tick; everything is made in create().
#pragma once

#include <Eigen/Core>
#include <memory>

#include "core/result.hpp"
#include "firmware/board/board_config.hpp"
#include "firmware/guide/button_panel.hpp"
#include "firmware/guide/content.hpp"
#include "firmware/guide/guide_scene.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "firmware/guide/guide_voice.hpp"
#include "firmware/guide/lamps.hpp"
#include "eval/player_view.hpp"
#include "firmware/report/guide_observer.hpp"
#include "firmware/workers/visitor_snapshot.hpp"
#include "hal/audio.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"
#include "render/renderer.hpp"

namespace kiosk::firmware {

class Guide {
 public:
  // Refused when the board's lines give no way to choose on this content's map (line_roles);
  // `content` is taken over only on success.
  // `defer_route_tables`: the planner's route tables wait for prepare_routes() (boot: the first
  // frame, in attract, needs none of them).
  static Result<std::unique_ptr<Guide>> create(std::unique_ptr<Content>&& content, const BoardConfig& board,
                                               GuideObserver& observer, bool defer_route_tables = false);
  // Builds what create() deferred; before the first tick that may start a route. Allocates.
  void prepare_routes() { player_->prepare_routes(); }

  // State: the machine's step on this tick's inputs, and its actions carried out (the motion
  // state to play; a dropped route stops the player and the voice).
  void decide(std::uint64_t tick, StateInputs& in, hal::AudioSink* speaker, std::int64_t now_ns);
  // Planner: a route chosen this tick plans its first leg; then one leg ahead.
  void plan(std::uint64_t tick, const VisitorSnapshot& visitor);
  // Pose: the player's tick (decode, blend, IK, gaze toward the visitor); first one more for
  // each period the loop skipped since the last tick (an overrun), so that the motion keeps to
  // the clock as the voice does, instead of slowing down with the frame rate.
  void pose(const VisitorSnapshot& visitor, std::uint64_t skipped_periods = 0);
  // Voice: the sentence of a leg the guide has just started on goes to the speaker.
  void speak(hal::AudioSink* speaker, std::int64_t now_ns);
  // What the projector shows this tick. `pose` is storage the frame points into.
  render::RenderFrame frame(std::int64_t now_ns, bool listening, bool show_poster, render::CharacterPose& pose);
  // Every overlay at once, drawn once before the counted ticks (shader warm-up).
  render::RenderFrame warm_up_frame(bool show_poster, render::CharacterPose& pose);

  const Content& content() const { return *content_; }
  ButtonPanel& buttons() { return buttons_; }
  Lamps& lamps() { return lamps_; }
  const Lamps& lamps() const { return lamps_; }
  const GuideStateMachine& machine() const { return machine_; }
  // What the player drew last is finite (a pose from broken motion is not): the health check
  // of frames rendered on newly swapped content.
  bool pose_finite() const;
  GuideVoice& voice() { return voice_; }
  const GuideScene& scene() const { return scene_; }

 private:
  Guide(std::unique_ptr<Content> content, const BoardConfig& board, GuideObserver& observer, LineRoles roles,
        std::unique_ptr<planner::GuidePlayer> player, eval::PlayerView view);
  Eigen::Vector3f visitor_or_default(const VisitorSnapshot& visitor) const;
  void note_trace_progress();
  void note_how_it_looks(const VisitorSnapshot& visitor);

  std::unique_ptr<const Content> content_;
  GuideObserver* observer_;
  ButtonPanel buttons_;
  Lamps lamps_;
  GuideStateMachine machine_;
  std::unique_ptr<planner::GuidePlayer> player_;
  GuideScene scene_;
  GuideVoice voice_;
  eval::PlayerView view_;                  // issue 22's measures of the pose, for the report
  const StateActions* actions_ = nullptr;  // this tick's, from decide()
  bool was_explaining_ = false;
  planner::TraceProgress trace_;  // of the route being explained
  // Where the guide assumes the visitor stands when the sensor sees nobody.
  Eigen::Vector3f default_visitor_ = {0.6f, 0.0f, 1.5f};
};

}  // namespace kiosk::firmware
