#include "firmware/service/self_test.hpp"

#include <algorithm>
#include <cstdio>

#include "core/file_io.hpp"
#include "firmware/appliance_steps.hpp"
#include "firmware/board/board.hpp"
#include "firmware/report/frame_recorder.hpp"
#include "firmware/service/self_test_parts.hpp"
#include "render/renderer.hpp"

namespace kiosk::firmware {
namespace {

enum class Device { kLines, kDepth, kMicrophone, kSpeaker };

// board.toml with every device but `d` switched off, so that board/ opens that one only.
BoardConfig only(const BoardConfig& c, Device d) {
  BoardConfig one = c;
  one.output_backend = "none";
  if (d != Device::kLines) one.input_backend = "none";
  if (d != Device::kDepth) one.depth_backend = "none";
  if (d != Device::kMicrophone) one.audio_capture_backend = "none";
  if (d != Device::kSpeaker) one.audio_playback_backend = "none";
  return one;
}

// One device's own Board: its failure to open is its part's failure.
Status open_device(Board& b, const BoardConfig& config, Device d, const BoardOptions& options) {
  b.config = only(config, d);
  open_clock_and_notifier(b, options);
  return open_devices(b, options);
}

// The test pattern with the readings over it: a panel of lines on the board, the microphone's
// level as a bar under it (the route's reveal: full length is 0 dBFS, empty -60), the nearest
// person as a marker at their x along the wall.
class Wall {
 public:
  static Result<std::unique_ptr<Wall>> open(hal::Display& display, const BoardConfig& board,
                                            const std::filesystem::path& content) {
    auto motion = motion::MotionDatabase::open_file((content / "motion.blob").string());
    if (!motion) return motion.error();
    auto map_file = map::MapFile::open((content / "map.blob").string());
    if (!map_file) return map_file.error();
    render::RendererConfig config = renderer_config(map_file->view().board(), board);
    const render::BoardGeometry& g = config.board;
    const auto w = static_cast<float>(g.width_m), h = static_cast<float>(g.height_m);
    const Eigen::Vector2f ll = g.lower_left_wall_m.cast<float>();
    config.layout.list_width_m = 0.7f * w;
    config.layout.list_top_left_wall_m = ll + Eigen::Vector2f(0.15f * w, h - 0.14f);
    if (Status s = display.begin_frame(); !s) return s.error();
    auto renderer = render::Renderer::create(motion->skeleton(), config);
    if (!renderer) return renderer.error();
    return std::unique_ptr<Wall>(new Wall(display, std::move(*renderer)));
  }

  Status show(std::span<const std::string> lines, int highlighted, double level_dbfs,
              const std::optional<PersonSeen>& person) {
    const render::RendererConfig& c = renderer_->config();
    const render::OverlayLayout& l = c.layout;
    render::RenderFrame frame;
    frame.test_pattern = true;
    frame.overlays.list = {lines, highlighted, "self-test / セルフテスト"};
    const float bottom = l.list_top_left_wall_m.y() - l.list_row_m * (static_cast<float>(lines.size()) + 1.3f);
    bar_[0] = {l.list_top_left_wall_m.x(), bottom - 0.05f, 0};
    bar_[1] = {l.list_top_left_wall_m.x() + l.list_width_m, bottom - 0.05f, 0};
    frame.overlays.route_world = bar_;
    frame.overlays.current_leg = {bar_, static_cast<float>(std::clamp((level_dbfs + 60.0) / 60.0, 0.0, 1.0))};
    render::Marker marker;
    if (person) {
      const Eigen::Vector2f ll = c.board.lower_left_wall_m.cast<float>();
      const float x = std::clamp(person->x_m, ll.x() + 0.05f, ll.x() + static_cast<float>(c.board.width_m) - 0.3f);
      label_ = "person " + std::to_string(static_cast<int>(person->z_m * 100)) + " cm out";
      marker = {render::MarkerKind::kYouAreHere, {x, ll.y() + 0.16f, 0}, label_};
      frame.overlays.markers = {&marker, 1};
    }
    if (Status s = display_->begin_frame(); !s) return s;
    const hal::DisplaySize size = display_->size();
    if (Status s = renderer_->render(frame, {display_->framebuffer(), size.width_px, size.height_px}); !s) return s;
    return display_->present();
  }

 private:
  Wall(hal::Display& display, std::unique_ptr<render::Renderer> renderer)
      : display_(&display), renderer_(std::move(renderer)) {}
  hal::Display* display_;
  std::unique_ptr<render::Renderer> renderer_;
  Eigen::Vector3f bar_[2];
  std::string label_;
};

std::string dbfs_text(double v) {
  char t[32];
  std::snprintf(t, sizeof t, "%.1f dBFS", std::max(v, -99.9));
  return t;
}

std::string line_for(const char* part, const PartReport& p) {
  return std::string(part) + ": " + part_result_name(p.result);
}

// Everything opened, then stepped once a period on the board's clock for the test's window.
class SelfTest {
 public:
  SelfTest(const ApplianceOptions& options, const BoardConfig& config)
      : options_(options), board_options_{options.fast, options.scenario} {
    report_.board = config.name;
    report_.window_s = times_.window_s;
    screen_.config = config;
    open_clock_and_notifier(screen_, board_options_);
    open_parts(config);
    open_wall(config);
  }

  SelfTestReport run() {
    hal::Clock& clock = *screen_.clock;
    const auto period_ns = static_cast<std::int64_t>(1e9 / screen_.config.fps);
    const std::int64_t t0 = clock.now_ns();
    for (Board* b : {&lines_, &depth_, &mic_, &speaker_}) b->checks->script_starts(t0);
    if (mic_.microphone)
      mic_check_ = std::make_unique<MicrophoneCheck>(*mic_.microphone, t0 + seconds_ns(times_.mic_from_s),
                                                     t0 + seconds_ns(times_.mic_to_s));
    play_tone(t0);
    for (std::int64_t k = 0; k * period_ns < seconds_ns(times_.window_s); ++k) {
      clock.sleep_until_ns(t0 + k * period_ns);
      const std::int64_t now = clock.now_ns();
      if (buttons_check_) buttons_check_->step(now);
      if (mic_check_) mic_check_->step(now);
      if (depth_check_) depth_check_->step(now, now + period_ns / 2, static_cast<double>(now - t0) * 1e-9);
      draw(static_cast<double>(now - t0) * 1e-9, static_cast<std::uint64_t>(k));
    }
    finish();
    return report_;
  }

  // The sim speaker's recording (voice.wav) beside the frames, as the appliance saves it.
  Status save_recordings() { return speaker_.checks->save_recordings(options_.frames_out); }

 private:
  static std::int64_t seconds_ns(double s) { return static_cast<std::int64_t>(s * 1e9); }

  void open_parts(const BoardConfig& c) {
    const std::string src = c.source.string() + ": ";
    if (Status s = open_device(lines_, c, Device::kLines, board_options_); !s)
      report_.buttons.failed(s.error().message);
    else if (!lines_.lines || lines_.lines->names().empty()) report_.buttons.absent(src + "no [[input.line]]");
    else buttons_check_ = std::make_unique<ButtonsCheck>(*lines_.lines);
    if (Status s = open_device(depth_, c, Device::kDepth, board_options_); !s) report_.depth.failed(s.error().message);
    else if (!depth_.depth) report_.depth.absent(src + "depth.backend = \"" + c.depth_backend + "\"");
    else if (auto check = DepthCheck::create(*depth_.depth, tracker_settings(c)); !check)
      report_.depth.failed(check.error().message);
    else depth_check_ = std::move(*check);
    if (Status s = open_device(mic_, c, Device::kMicrophone, board_options_); !s)
      report_.microphone.failed(s.error().message);
    else if (!mic_.microphone) report_.microphone.absent(src + "audio.capture_backend = \"none\"");
    if (Status s = open_device(speaker_, c, Device::kSpeaker, board_options_); !s)
      report_.speaker.failed(s.error().message);
    else if (!speaker_.speaker) report_.speaker.absent(src + "audio.playback_backend = \"none\"");
  }

  void open_wall(const BoardConfig& c) {
    if (Status s = open_display(screen_); !s) return report_.display.failed(s.error().message);
    report_.device = screen_.display->describe();
    const hal::DisplaySize size = screen_.display->size();
    report_.width_px = size.width_px, report_.height_px = size.height_px;
    auto wall = Wall::open(*screen_.display, c, options_.content);
    if (!wall) return report_.display.failed("the test pattern: " + wall.error().message);
    wall_ = std::move(*wall);
    if (options_.frames_out.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_out, ec);
    if (ec) return report_.display.failed(options_.frames_out.string() + ": " + ec.message());
    frames_ = std::make_unique<FrameRecorder>(options_.frames_out, options_.frame_every, size);
  }

  void play_tone(std::int64_t t0) {
    if (!speaker_.speaker) return;
    hal::AudioSink& sink = *speaker_.speaker;
    const std::vector<std::int16_t> tone = make_tone(sink.rate_hz(), times_.tone_hz, times_.tone_s, times_.tone_peak);
    LevelMeter level;
    for (std::int16_t s : tone) level.add(s);
    report_.tone_hz = times_.tone_hz, report_.tone_s = times_.tone_s, report_.tone_rms_dbfs = level.rms_dbfs();
    if (Status s = sink.play(t0, tone); !s) return report_.speaker.failed(s.error().message);
    char text[120];
    std::snprintf(text, sizeof text, "%.0f Hz tone for %.1f s at %.1f dBFS RMS (%d Hz): listen for it", times_.tone_hz,
                  times_.tone_s, report_.tone_rms_dbfs, sink.rate_hz());
    report_.speaker.ok(text);
  }

  // The panel's lines as they stand at t_s; the part being measured now is highlighted.
  void draw(double t_s, std::uint64_t frame) {
    if (!wall_) return;
    const hal::DisplayStats st = screen_.display->presentation_stats();
    lines_text_.assign({"display: " + std::to_string(st.frames_shown) + " frames shown",
                        speaker_.speaker
                            ? (t_s < times_.tone_s ? "speaker: 1 kHz tone playing" : "speaker: tone played")
                            : line_for("speaker", report_.speaker),
                        mic_text(), depth_text(), buttons_text()});
    int highlighted = 0;
    if (speaker_.speaker && t_s < times_.tone_s) highlighted = 1;
    else if (mic_check_ && !mic_check_->measured()) highlighted = 2;
    else if (depth_check_) highlighted = 3;
    const std::optional<PersonSeen> none;
    const double level = mic_check_ ? mic_check_->live_dbfs() : -HUGE_VAL;
    if (Status s = wall_->show(lines_text_, highlighted, level, depth_check_ ? depth_check_->person() : none); !s) {
      report_.display.failed(s.error().message);
      wall_.reset();
      return;
    }
    if (frames_)
      if (Status s = frames_->capture(*screen_.display, frame); !s) report_.display.failed(s.error().message);
  }

  std::string mic_text() const {
    if (!mic_check_) return line_for("microphone", report_.microphone);
    return "microphone: " + dbfs_text(mic_check_->live_dbfs()) + (mic_check_->measured() ? "" : " (measuring)");
  }
  std::string depth_text() const {
    if (!depth_check_) return line_for("depth", report_.depth);
    if (depth_check_->learning()) return "depth: learning the room";
    const auto& p = depth_check_->person();
    if (!p) return "depth: nobody seen";
    char t[64];
    std::snprintf(t, sizeof t, "depth: person x %.2f z %.2f m", p->x_m, p->z_m);
    return t;
  }
  std::string buttons_text() const {
    if (!buttons_check_) return line_for("buttons", report_.buttons);
    const std::string names = buttons_check_->changed_lines();
    return "buttons: " + (names.empty() ? std::string("press one") : names);
  }

  void finish() {
    if (buttons_check_) buttons_check_->finish(report_);
    if (mic_check_) mic_check_->finish(report_);
    if (depth_check_) depth_check_->finish(report_);
    if (!screen_.display) return;
    report_.display_stats = screen_.display->presentation_stats();
    if (report_.display.result == PartResult::kFailed) return;
    const hal::DisplayStats& st = report_.display_stats;
    const std::string counts = std::to_string(st.frames_presented) + " frames presented, " +
                               std::to_string(st.frames_shown) + " shown (" + std::to_string(report_.width_px) + "x" +
                               std::to_string(report_.height_px) + ", the test pattern)";
    if (st.frames_shown == 0) report_.display.failed(counts + ": none reached the screen");
    else report_.display.ok(counts);
  }

  const ApplianceOptions& options_;
  const BoardOptions board_options_;
  SelfTestTimes times_;
  SelfTestReport report_;
  Board screen_, lines_, depth_, mic_, speaker_;
  std::unique_ptr<Wall> wall_;
  std::unique_ptr<FrameRecorder> frames_;
  std::unique_ptr<ButtonsCheck> buttons_check_;
  std::unique_ptr<DepthCheck> depth_check_;
  std::unique_ptr<MicrophoneCheck> mic_check_;
  std::vector<std::string> lines_text_;
};

}  // namespace

int run_self_test(const ApplianceOptions& options) {
  auto config = load_board_config(options.board);
  if (!config) return std::fprintf(stderr, "guide-appliance: %s\n", config.error().message.c_str()), 1;
  if (!options.report.empty())
    if (Status s = check_output_path(options.report); !s)
      return std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str()), 1;
  SelfTest test(options, *config);
  const SelfTestReport report = test.run();
  if (Status s = test.save_recordings(); !s) std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
  std::fputs(self_test_text(report).c_str(), stdout);
  if (!options.report.empty())
    if (Status s = write_self_test_json(report, options.report); !s)
      return std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str()), 1;
  return report.ok() ? 0 : 1;
}

}  // namespace kiosk::firmware
