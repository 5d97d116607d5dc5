// CalibrationSession: the on-site calibration as a state machine over the buttons' debounced
// edges (pure logic: tests drive it with synthetic edges; calibration_mode.cpp feeds it the
// board's lines and draws what it says).
//
//   [prompt]   (only when the content's board no longer fits the saved calibration)
//              select: start; back: leave
//   marking    for each of the four registration marks in turn (lower-left, lower-right,
//              upper-right, upper-left; their printed names on the wall), first across, then up
//              and down: up / down move the crosshair (across: up = right, down = left; up and
//              down: as on the wall); select: this axis is right, on to the next; back: to the
//              previous axis or mark (from the first: leave without saving).
//   check      the four placed: the homography is solved (refused when degenerate: the reason
//              on the wall, the last mark stays to be corrected) and the check pattern shown;
//              select: save; back: leave without saving.
//
// Fast and fine steps from one button (held_steps_px): a press moves the crosshair 1 px; held,
// it moves on after 0.4 s at 20 px/s, and after 1.4 s at 200 px/s. The steps count from the
// edges' own times (the debouncer keeps them), so a press of a given length moves a given
// number of pixels, whenever the ticks fall.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "firmware/calibration/calibration_file.hpp"
#include "render/projection.hpp"

namespace kiosk::firmware {

enum class CalibrationButton { kUp, kDown, kSelect, kBack };

struct CalibrationEdge {
  CalibrationButton button = CalibrationButton::kSelect;
  bool pressed = true;  // false: released
  std::int64_t at_ns = 0;
};

// Pixels a press held for held_ns moves the crosshair (>= 1).
int held_steps_px(std::int64_t held_ns);

struct CalibrationMarkTarget {
  std::string name;                                    // as printed: "A lower-left"
  Eigen::Vector2d board_m = Eigen::Vector2d::Zero();   // from the board's lower-left corner
  Eigen::Vector2d start_px = Eigen::Vector2d::Zero();  // where the crosshair starts (rounded)
};

struct CalibrationSetup {
  render::BoardGeometry board;
  int width_px = 0, height_px = 0;  // the projector image
  std::array<CalibrationMarkTarget, 4> marks;
  std::string prompt;  // not empty: shown first (why a recalibration is needed)
};

class CalibrationSession {
 public:
  enum class Phase { kPrompt, kMarking, kCheck, kLeft, kSaveWanted };

  explicit CalibrationSession(CalibrationSetup setup);

  // The edges in time order, then advance() to the tick's time.
  void on_edge(const CalibrationEdge& edge);
  void advance(std::int64_t now_ns);

  Phase phase() const { return phase_; }
  int mark() const { return mark_; }  // 0..3, the mark being placed
  bool horizontal() const { return horizontal_; }
  Eigen::Vector2d crosshair_px() const;  // with the held button's steps so far
  // The marks placed so far (all four from kCheck on).
  std::span<const Eigen::Vector2d> placed() const {
    const bool all = phase_ == Phase::kCheck || phase_ == Phase::kSaveWanted;
    return {placed_.data(), static_cast<std::size_t>(all ? 4 : mark_)};
  }
  const std::string& error() const { return error_; }  // the last refusal, cleared by the next move
  const CalibrationSetup& setup() const { return setup_; }
  // kCheck / kSaveWanted: the new calibration and what to save.
  const std::optional<render::ProjectorCalibration>& candidate() const { return candidate_; }
  CalibrationRecord record() const;
  // The runner's answer to kSaveWanted: a failed save goes back to kCheck with the reason shown.
  void save_failed(const std::string& why);

 private:
  struct Hold {
    bool active = false;
    int direction = 0;  // +1 up, -1 down
    std::int64_t since_ns = 0;
  };
  Eigen::Vector2d step_px(int direction, int steps) const;
  void end_hold(std::int64_t at_ns);
  void select();
  void back();
  void clamp(Eigen::Vector2d& px) const;

  CalibrationSetup setup_;
  Phase phase_;
  int mark_ = 0;
  bool horizontal_ = true;
  Eigen::Vector2d base_px_;
  Hold hold_;
  std::int64_t now_ns_ = 0;
  std::array<Eigen::Vector2d, 4> placed_{};
  std::optional<render::ProjectorCalibration> candidate_;
  std::string error_;
};

}  // namespace kiosk::firmware
