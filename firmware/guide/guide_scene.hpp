// What the projector shows in each state, as the renderer's overlay scene: the destination
// list (a window of rows around the cursor) while choosing; the heard destination with its
// question while confirming; during an explanation the whole route faint, the legs traced so
// far and the current one revealed as far as the finger has got, the glow at the pointed
// spot, the "you are here" and destination markers and the leg's sentence as subtitles. The
// route and how far it is traced are the Guide's RouteExplanation and TraceProgress.
// Every string is made at construction (and handed to Renderer::prepare_text); scene() only
// points into them, so a frame allocates nothing.
#pragma once

#include <string>
#include <vector>

#include "firmware/guide/content.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"
#include "render/overlays.hpp"

namespace kiosk::firmware {

struct SceneInputs {
  const GuideStateMachine* machine = nullptr;
  const planner::TickOutput* pose = nullptr;
  const planner::TraceProgress* trace = nullptr;  // how far the route being explained is traced
  bool explaining = false;                        // the player is on the route
  bool listening = false;                         // push-to-talk is held: shown in the list's title
  bool voiced = false;                            // the guide speaks: subtitles follow its sentence, word by word
  int spoken_leg = -1;                            // the leg whose sentence is spoken (voiced)
  std::string_view spoken_en;                     // that sentence as far as it is spoken (voiced)
};

class GuideScene {
 public:
  static constexpr int kListRows = 8;

  explicit GuideScene(const Content& content);

  // Valid until the next call; points into this object and the content.
  render::OverlayScene scene(const SceneInputs& in);
  // Every string the scene can show.
  std::vector<std::string> strings() const;
  // One scene with every kind of overlay at once (list, route, traced leg, glow, markers,
  // subtitles), drawn once at boot so that the GL driver compiles every shader variant there
  // and not in a tick (llvmpipe compiles them, and allocates, the first time a state is drawn).
  render::OverlayScene everything();

 private:
  void route_overlay(const planner::RouteExplanation& route, const SceneInputs& in, render::OverlayScene& s);
  void list_overlay(const SceneInputs& in, render::OverlayScene& s);
  void candidate_overlay(const GuideStateMachine& m, render::OverlayScene& s);

  const Content* content_;
  std::vector<render::Marker> markers_;      // [0] you are here, [1] the destination (label set per route)
  std::vector<std::string> confirm_titles_;  // by destination
  std::string list_title_ = "Where would you like to go?";
  std::string listening_title_ = "Listening...  say where you would like to go";
  std::string explaining_title_ = "The way to";
  std::vector<std::string> destination_title_;  // by destination: "The way to the Library"
  // Several heard candidates: "1  Main Gate", "2  Station" ([number][destination], made at
  // construction) copied into candidate_items_ (capacity reserved: no allocation per tick).
  std::vector<std::string> numbered_[3];
  std::vector<std::string> candidate_items_;
  std::string choose_title_ = "Which one?  say its number, or up/down + select";
};

}  // namespace kiosk::firmware
