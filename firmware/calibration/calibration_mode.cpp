#include "firmware/calibration/calibration_mode.hpp"

#include <cmath>
#include <cstdio>

#include "firmware/appliance_steps.hpp"
#include "firmware/board/board.hpp"
#include "firmware/calibration/calibration_buttons.hpp"
#include "firmware/calibration/calibration_session.hpp"
#include "firmware/report/frame_recorder.hpp"
#include "map/registration_names.hpp"

namespace kiosk::firmware {
namespace {

// board.toml with only the display and the input lines kept: what calibration opens.
BoardConfig display_and_lines(const BoardConfig& c) {
  BoardConfig one = c;
  one.output_backend = "none";
  one.depth_backend = "none";
  one.audio_capture_backend = "none";
  one.audio_playback_backend = "none";
  return one;
}

// The enter buttons all active at the first read, and still (debounced) a debounce time later.
// Nothing held: no wait at all, so a normal boot pays one poll.
bool enter_buttons_held(Board& b, CalibrationButtons& buttons) {
  const std::vector<std::string>& names = b.config.calibration.enter_buttons;
  if (names.empty() || !b.lines) return false;
  const std::int64_t t0 = b.clock->now_ns() + 1'000'000;  // a press scripted at t = 0 is in
  b.clock->sleep_until_ns(t0);
  buttons.read(*b.lines, t0);
  double debounce_ms = 0;
  for (const std::string& name : names) {
    const int line = b.config.line_index(name);
    if (!buttons.raw_active(line)) return false;
    debounce_ms = std::max(debounce_ms, b.config.lines[line].debounce_ms);
  }
  const std::int64_t t1 = t0 + static_cast<std::int64_t>((debounce_ms + 1) * 1e6);
  b.clock->sleep_until_ns(t1);
  buttons.read(*b.lines, t1);
  for (const std::string& name : names)
    if (!buttons.stable_active(b.config.line_index(name))) return false;
  return true;
}

// The marks a session places: the map's four nearest the corners, with their printed names,
// starting where the saved calibration (when it fits) or the default framing puts them.
Result<CalibrationSetup> session_setup(const Content& content, const render::RendererConfig& config,
                                       const std::optional<CalibrationRecord>& fitting, std::string prompt) {
  const map::MapView& map = content.map.view();
  const auto marks = map.registration_marks();
  const auto w = static_cast<float>(config.board.width_m), h = static_cast<float>(config.board.height_m);
  const auto corners = map::corner_registration_marks(marks, w, h);
  if (!corners)
    return make_error(map.name() + ": the map has " + std::to_string(marks.size()) +
                      " registration marks; calibration needs 4, one near each corner of the board");
  CalibrationSetup s;
  s.board = config.board;
  s.width_px = config.calibration.width_px, s.height_px = config.calibration.height_px;
  s.prompt = std::move(prompt);
  auto framing = render::solve_board_homography(config.board, config.calibration);
  if (!framing) return framing.error();
  for (int i = 0; i < 4; ++i) {
    const map::RegistrationMark& m = marks[(*corners)[i]];
    CalibrationMarkTarget& t = s.marks[i];
    t.name = map::registration_mark_name((*corners)[i], m, w, h);
    t.board_m = Eigen::Vector2d(m.u_m, m.v_m);
    t.start_px = framing->to_px(config.board.lower_left_wall_m + t.board_m);
    if (fitting)
      t.start_px = fitting->marks[i].px.cwiseProduct(
          Eigen::Vector2d(static_cast<double>(s.width_px) / fitting->image_width_px,
                          static_cast<double>(s.height_px) / fitting->image_height_px));
    t.start_px = t.start_px.array().round().matrix();
  }
  return s;
}

enum class SessionEnd { kSaved, kLeft, kTimeUp };

// One session on the board's display: ticks at the board's rate until saved, left, or the
// time is up; the frames go to the recorder when there is one. Its strings are made when the
// session starts or a mark is saved, not per frame.
class SessionRun {
 public:
  SessionRun(Board& b, CalibrationButtons& buttons, CalibrationSetup setup)
      : b_(b), buttons_(buttons), session_(std::move(setup)) {
    for (int i = 0; i < 4; ++i) mark_titles_[i] = "Mark " + session_.setup().marks[i].name;  // not per frame
  }

  Result<SessionEnd> run(render::Renderer& renderer, const std::filesystem::path& file, FrameRecorder* frames,
                         std::int64_t deadline_ns) {
    const auto period_ns = static_cast<std::int64_t>(1e9 / b_.config.fps);
    const std::int64_t t0 = b_.clock->now_ns();
    std::int64_t saved_at = -1;
    for (std::int64_t k = 0;; ++k) {
      b_.clock->sleep_until_ns(t0 + k * period_ns);
      const std::int64_t now = b_.clock->now_ns();
      if (saved_at >= 0 && now - saved_at > 1'000'000'000) return SessionEnd::kSaved;  // "saved" shown 1 s
      if (deadline_ns > 0 && now >= deadline_ns) return SessionEnd::kTimeUp;
      if (b_.lines)
        for (const CalibrationEdge& e : buttons_.read(*b_.lines, now)) session_.on_edge(e);
      session_.advance(now);
      if (session_.phase() == CalibrationSession::Phase::kLeft) return SessionEnd::kLeft;
      if (session_.phase() == CalibrationSession::Phase::kCheck && !in_check_) {
        if (Status s = renderer.set_calibration(*session_.candidate()); !s) return s.error();
        in_check_ = true;
      }
      if (session_.phase() == CalibrationSession::Phase::kSaveWanted && saved_at < 0) {
        if (Status s = save_calibration(file, session_.record()); !s) session_.save_failed(s.error().message);
        else saved_at = now, saved_file_ = file.string(), record_ = session_.record();
      }
      if (Status s = draw(renderer, saved_at >= 0); !s) return s.error();
      b_.notifier->watchdog();
      if (frames)
        if (Status s = frames->capture(*b_.display, static_cast<std::uint64_t>(k)); !s) return s.error();
    }
  }

  const CalibrationRecord& record() const { return record_; }

 private:
  Status draw(render::Renderer& renderer, bool saved) {
    using Mode = render::CalibrationScreen::Mode;
    using Phase = CalibrationSession::Phase;
    render::CalibrationScreen screen;
    const CalibrationSetup& setup = session_.setup();
    lines_count_ = 0;
    if (saved) {
      screen.mode = Mode::kMessage;
      title_ = "Calibration saved / 保存しました";
      add_line(saved_file_);
    } else if (session_.phase() == Phase::kPrompt) {
      screen.mode = Mode::kMessage;
      title_ = "Recalibration needed / 再調整が必要です";
      add_line(setup.prompt);
      add_line("select: calibrate the projector now");
    } else if (session_.phase() == Phase::kMarking) {
      screen.mode = Mode::kCrosshair;
      screen.crosshair_px = session_.crosshair_px();
      screen.horizontal = session_.horizontal();
      screen.placed = session_.placed();
      title_ = mark_titles_[session_.mark()];
      add_line(session_.horizontal() ? "across: up = right, down = left (hold: faster)"
                                     : "up and down: up = up, down = down (hold: faster)");
      add_line("select: next   back: previous");
      std::snprintf(where_, sizeof where_, "x %.0f  y %.0f px", screen.crosshair_px.x(), screen.crosshair_px.y());
      lines_[lines_count_++] = where_;
    } else {
      screen.mode = Mode::kCheck;
      for (int i = 0; i < 4; ++i)
        marks_[i] = {setup.board.lower_left_wall_m + setup.marks[i].board_m, setup.marks[i].name};
      screen.marks = marks_;
      title_ = "Check: every cross on its printed mark?";
      add_line("select: save   back: leave without saving");
    }
    screen.title = title_;
    screen.lines = {lines_.data(), lines_count_};
    screen.error = session_.error();
    render::RenderFrame frame;
    frame.calibration = &screen;
    if (Status s = b_.display->begin_frame(); !s) return s;
    const hal::DisplaySize size = b_.display->size();
    if (Status s = renderer.render(frame, {b_.display->framebuffer(), size.width_px, size.height_px}); !s) return s;
    return b_.display->present();
  }

  void add_line(std::string_view line) { lines_[lines_count_++] = line; }

  Board& b_;
  CalibrationButtons& buttons_;
  CalibrationSession session_;
  bool in_check_ = false;
  std::array<std::string, 4> mark_titles_;
  std::string_view title_;
  std::string saved_file_;
  std::array<std::string_view, 4> lines_{};
  std::size_t lines_count_ = 0;
  char where_[64] = {};
  std::array<render::CalibrationMarkView, 4> marks_{};
  CalibrationRecord record_;
};

// Sessions until one is saved; left without saving: done, unless the old calibration does not
// fit (`mismatch`), then the prompt again. Returns the saved record, or none.
Result<std::optional<CalibrationRecord>> run_sessions(Board& b, CalibrationButtons& buttons, const Content& content,
                                                      const std::optional<CalibrationRecord>& saved,
                                                      const std::string& mismatch,
                                                      const CalibrationBootOptions& options) {
  if (Status s = open_display(b); !s) return s.error();
  const render::RendererConfig config = renderer_config(content.map.view().board(), b.config);
  if (Status s = b.display->begin_frame(); !s) return s.error();
  auto renderer = render::Renderer::create(content.motion.skeleton(), config);
  if (!renderer) return renderer.error();
  (*renderer)->prepare_text("x y px 0123456789");  // the crosshair's position, rasterised once
  std::unique_ptr<FrameRecorder> frames;
  if (!options.frames_out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.frames_out / "calibration", ec);
    if (ec) return make_error((options.frames_out / "calibration").string() + ": " + ec.message());
    frames =
        std::make_unique<FrameRecorder>(options.frames_out / "calibration", options.frame_every, b.display->size());
  }
  const std::optional<double> limit_s = b.scripted_duration_s;
  const std::int64_t deadline = limit_s ? b.clock->now_ns() + static_cast<std::int64_t>(*limit_s * 1e9) : 0;
  b.notifier->ready("calibrating the projector");  // a session may take minutes: not a hung start
  for (;;) {
    auto setup = session_setup(content, config, mismatch.empty() ? saved : std::nullopt, mismatch);
    if (!setup) return setup.error();
    SessionRun run(b, buttons, std::move(*setup));
    (void)renderer.value()->set_calibration(config.calibration);
    auto end = run.run(**renderer, b.config.calibration.file, frames.get(), deadline);
    if (!end) return end.error();
    if (*end == SessionEnd::kSaved) return std::optional<CalibrationRecord>(run.record());
    if (mismatch.empty()) return saved;
    if (*end == SessionEnd::kTimeUp)
      return make_error(b.config.calibration.file.string() + ": " + mismatch +
                        ": recalibrate the projector (the guide would draw off the map)");
  }
}

// What the guide will draw with, on stderr beside the boot's other lines.
std::optional<CalibrationRecord> noted(std::optional<CalibrationRecord> record, const std::filesystem::path& file) {
  if (record)
    std::fprintf(stderr, "guide-appliance: projector calibration from %s (board %.3f x %.3f m)\n", file.c_str(),
                 record->board_width_m, record->board_height_m);
  else std::fprintf(stderr, "guide-appliance: projector calibration: none saved, the default framing\n");
  return record;
}

}  // namespace

std::filesystem::path calibration_file(const BoardConfig& board, const CalibrationBootOptions& options) {
  if (board.calibration.file_named || options.update_data_dir.empty()) return board.calibration.file;
  return options.update_data_dir / kCalibrationFileName;
}

Result<std::optional<CalibrationRecord>> calibration_for_boot(const BoardConfig& board, const Content& content,
                                                              const CalibrationBootOptions& options) {
  const std::filesystem::path file = calibration_file(board, options);
  std::optional<CalibrationRecord> saved;
  if (auto loaded = load_calibration(file); !loaded)
    std::fprintf(stderr, "guide-appliance: %s (drawing with the default framing)\n", loaded.error().message.c_str());
  else saved = std::move(*loaded);
  const map::BoardRecord& br = content.map.view().board();
  const std::string mismatch = saved ? board_mismatch(*saved, br.width_m, br.height_m) : std::string();
  if (board.calibration.enter_buttons.empty() && !options.asked && mismatch.empty()) return noted(saved, file);
  Board b;
  b.config = display_and_lines(board);
  b.config.calibration.file = file;
  const BoardOptions board_options{options.simulated_clock, options.scenario};
  open_clock_and_notifier(b, board_options);
  if (Status s = open_devices(b, board_options); !s) return s.error();
  b.checks->script_starts(b.clock->now_ns());
  CalibrationButtons buttons(b.config);
  if (!options.asked && mismatch.empty() && !enter_buttons_held(b, buttons)) return noted(saved, file);
  for (const char* role : {"up", "down", "select", "back"})
    if (board.line_index(role) < 0)
      return make_error(board.source.string() + ": calibration needs the input lines up, down, select and back; \"" +
                        role + "\" is missing");
  auto after = run_sessions(b, buttons, content, saved, mismatch, options);
  if (!after) return after.error();
  return noted(std::move(*after), file);
}

Status apply_calibration(render::RendererConfig& config, const std::optional<CalibrationRecord>& record) {
  if (!record) return {};
  auto c = projector_calibration(*record, config.board, config.calibration.width_px, config.calibration.height_px);
  if (!c) return c.error();
  config.calibration = *c;
  return {};
}

}  // namespace kiosk::firmware
