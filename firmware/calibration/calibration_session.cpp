#include "firmware/calibration/calibration_session.hpp"

#include <algorithm>
#include <cmath>

#include "render/registration.hpp"

namespace kiosk::firmware {
namespace {

// In integer nanoseconds, so that a hold of a given length gives its steps exactly.
constexpr std::int64_t kRepeatAfterNs = 400'000'000, kFastAfterNs = 1'400'000'000;
constexpr std::int64_t kSlowPxPerS = 20, kFastPxPerS = 200;

}  // namespace

int held_steps_px(std::int64_t held_ns) {
  if (held_ns < kRepeatAfterNs) return 1;
  const std::int64_t slow = (std::min(held_ns, kFastAfterNs) - kRepeatAfterNs) * kSlowPxPerS / 1'000'000'000;
  const std::int64_t fast = std::max<std::int64_t>(held_ns - kFastAfterNs, 0) * kFastPxPerS / 1'000'000'000;
  return static_cast<int>(std::min<std::int64_t>(1 + slow + fast, 1'000'000));
}

CalibrationSession::CalibrationSession(CalibrationSetup setup)
    : setup_(std::move(setup)),
      phase_(setup_.prompt.empty() ? Phase::kMarking : Phase::kPrompt),
      base_px_(setup_.marks[0].start_px) {
  clamp(base_px_);
}

void CalibrationSession::clamp(Eigen::Vector2d& px) const {
  px.x() = std::clamp(px.x(), 0.0, static_cast<double>(setup_.width_px - 1));
  px.y() = std::clamp(px.y(), 0.0, static_cast<double>(setup_.height_px - 1));
}

// Across: up is right (+x); up and down: up is up on the wall (-y in the image).
Eigen::Vector2d CalibrationSession::step_px(int direction, int steps) const {
  const double d = static_cast<double>(direction * steps);
  return horizontal_ ? Eigen::Vector2d(d, 0) : Eigen::Vector2d(0, -d);
}

Eigen::Vector2d CalibrationSession::crosshair_px() const {
  Eigen::Vector2d p = base_px_;
  if (hold_.active) p += step_px(hold_.direction, held_steps_px(now_ns_ - hold_.since_ns));
  clamp(p);
  return p;
}

void CalibrationSession::end_hold(std::int64_t at_ns) {
  if (!hold_.active) return;
  base_px_ += step_px(hold_.direction, held_steps_px(at_ns - hold_.since_ns));
  clamp(base_px_);
  hold_.active = false;
}

void CalibrationSession::advance(std::int64_t now_ns) { now_ns_ = std::max(now_ns_, now_ns); }

void CalibrationSession::on_edge(const CalibrationEdge& e) {
  advance(e.at_ns);
  const bool move = e.button == CalibrationButton::kUp || e.button == CalibrationButton::kDown;
  const int direction = e.button == CalibrationButton::kUp ? 1 : -1;
  if (move && phase_ == Phase::kMarking) {
    // One button moves at a time; a release without its press (held since before) is ignored.
    if (e.pressed && !hold_.active) {
      hold_ = {true, direction, e.at_ns};
      error_.clear();
    } else if (!e.pressed && hold_.active && hold_.direction == direction) {
      end_hold(e.at_ns);
    }
    return;
  }
  if (move || !e.pressed) return;
  end_hold(e.at_ns);
  e.button == CalibrationButton::kSelect ? select() : back();
}

void CalibrationSession::select() {
  switch (phase_) {
    case Phase::kPrompt:
      phase_ = Phase::kMarking;
      return;
    case Phase::kCheck:
      phase_ = Phase::kSaveWanted;
      return;
    case Phase::kMarking:
      break;
    default:
      return;
  }
  if (horizontal_) {
    horizontal_ = false;
    return;
  }
  placed_[mark_] = base_px_;
  if (mark_ < 3) {
    ++mark_;
    horizontal_ = true;
    base_px_ = setup_.marks[mark_].start_px;
    clamp(base_px_);
    return;
  }
  std::array<render::PlacedMark, 4> marks;
  for (int i = 0; i < 4; ++i)
    marks[i] = {setup_.marks[i].name, setup_.board.lower_left_wall_m + setup_.marks[i].board_m, placed_[i]};
  auto calibration = render::calibration_from_marks(setup_.board, marks, setup_.width_px, setup_.height_px);
  if (!calibration) {
    error_ = calibration.error().message + "; back to correct it";
    return;
  }
  candidate_ = *calibration;
  error_.clear();
  phase_ = Phase::kCheck;
}

void CalibrationSession::back() {
  error_.clear();
  switch (phase_) {
    case Phase::kPrompt:
    case Phase::kCheck:
      phase_ = Phase::kLeft;
      return;
    case Phase::kMarking:
      break;
    default:
      return;
  }
  if (!horizontal_) {
    horizontal_ = true;
  } else if (mark_ == 0) {
    phase_ = Phase::kLeft;
  } else {
    --mark_;
    horizontal_ = false;
    base_px_ = placed_[mark_];
  }
}

void CalibrationSession::save_failed(const std::string& why) {
  if (phase_ != Phase::kSaveWanted) return;
  phase_ = Phase::kCheck;
  error_ = "not saved: " + why;
}

namespace {

// Board metres from the blob's floats, to the micrometre: "0.02" in the file, not
// "0.019999999552965164".
double micrometres(double m) { return std::round(m * 1e6) / 1e6; }

}  // namespace

CalibrationRecord CalibrationSession::record() const {
  CalibrationRecord r;
  r.board_width_m = micrometres(setup_.board.width_m), r.board_height_m = micrometres(setup_.board.height_m);
  r.image_width_px = setup_.width_px, r.image_height_px = setup_.height_px;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d board_m(micrometres(setup_.marks[i].board_m.x()), micrometres(setup_.marks[i].board_m.y()));
    r.marks[i] = {setup_.marks[i].name, board_m, placed_[i]};
  }
  return r;
}

}  // namespace kiosk::firmware
