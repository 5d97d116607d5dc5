// Boot: everything the loop needs, in the order that gets a first frame out soonest. Slow,
// optional work (the poster for the sim's wall view) is started on a thread and picked up
// after the first frame.
#include <thread>

#include "firmware/appliance_parts.hpp"
#include "firmware/appliance_steps.hpp"
#include "firmware/calibration/calibration_mode.hpp"
#include "firmware/guide/character_choice.hpp"
#include "firmware/service/content_versions.hpp"
#include "hal/clock/monotonic_clock.hpp"
#include "planner/arm_chain.hpp"
#include "render/image_io/png_image.hpp"

namespace kiosk::firmware {
namespace {

// Boot phases in ms since process start, for the report.
class BootTimer {
 public:
  BootTimer(std::vector<std::pair<std::string, double>>& out, std::int64_t start_ns)
      : out_(&out), start_ns_(start_ns) {}
  void done(const char* phase) {
    out_->emplace_back(phase, static_cast<double>(hal::MonotonicClock().now_ns() - start_ns_) * 1e-6);
  }

 private:
  std::vector<std::pair<std::string, double>>* out_;
  std::int64_t start_ns_;
};

// Tracking, the Guide and the loop's machinery (on boot's second thread).
Status make_runtime(ApplianceParts& p) {
  auto feed = VisitorFeed::create(*p.board.depth, tracker_settings(p.board.config));
  if (!feed) return feed.error();
  p.visitor = std::move(*feed);
  // The route tables are built after the first frame (get_ready_for_visitors): ~80 ms off it.
  auto guide = Guide::create(std::move(p.boot_content), p.board.config, *p.observer, true);
  if (!guide) return guide.error();
  p.guide = std::move(*guide);
  p.log_observer->set_destination_names(&p.guide->content().names_en);
  const double period_us = 1e6 / p.board.config.fps;
  // Budgets per stage (µs): the whole tick must fit in budget_share of the period.
  std::array<double, kStageCount> budgets{500, 200, 200, 200, 4000, 1500, 2000, period_us * 0.6, 5000};
  p.timer = std::make_unique<StageTimer>(16384, budgets);
  p.loop = std::make_unique<TickLoop>(*p.board.clock, static_cast<std::int64_t>(1e9 / p.board.config.fps));
  return {};
}

// The elbow of the arm the guide points with (the planner's and runtime/eval's): its forearm
// and hand stay solid over the board. -1 when the motion has no such arm (the player refuses it).
int pointing_elbow(const motion::MotionDatabase& motion) {
  auto arm = planner::find_arm_chain(motion.skeleton(), motion.fingertip_joint());
  return arm ? arm->joints[static_cast<std::size_t>(arm->shoulder_index + 1)] : -1;
}

Status make_renderer(ApplianceParts& p, const Content& content) {
  if (Status s = p.board.display->begin_frame(); !s) return s;
  render::RendererConfig config = renderer_config(content.map.view().board(), p.board.config);
  config.body_over_board.pointing_elbow = pointing_elbow(content.motion);
  if (Status s = apply_calibration(config, p.calibration); !s) return s;
  auto renderer = render::Renderer::create(content.motion.skeleton(), config);
  if (!renderer) return renderer.error();
  p.renderer = std::move(*renderer);
  auto character = choose_character(*p.renderer, p.board.config.character, p.options.content, content);
  if (!character) return character.error();
  // The first frame (attract) shows no text but the marker label; the rest of the strings
  // are rasterised after it (Appliance::run), before the first counted tick.
  p.renderer->prepare_text("You are here");
  if (!p.options.frames_out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(p.options.frames_out, ec);
    if (ec) return make_error(p.options.frames_out.string() + ": " + ec.message());
    p.frames = std::make_unique<FrameRecorder>(p.options.frames_out, p.options.frame_every, p.board.display->size());
  }
  return {};
}

std::int64_t duration_ns(const ApplianceOptions& options, const Board& board) {
  const std::optional<double> s = options.duration_s ? options.duration_s : board.scripted_duration_s;
  return s ? static_cast<std::int64_t>(*s * 1e9) : 0;
}

// The event log's thread and the Guide's one observer (the report's recorder and the log).
void start_event_log(ApplianceParts& p, const ApplianceOptions& options) {
  std::shared_ptr<LogSink> sink = options.log_sink;
  if (!sink) sink = default_log_sink();
  p.logger = std::make_unique<EventLogger>(std::move(sink));
  p.log_observer = std::make_unique<LogObserver>(*p.logger, 1.0 / p.board.config.fps);
  p.observer = std::make_unique<ObserverTee>(p.recorder, *p.log_observer);
}

void log_boot(ApplianceParts& p, const Content& booted) {
  LogEvent e;
  e.kind = LogKind::kBoot;
  e.set_text(content_versions_text(booted) + " (board " + p.board.config.name + ")");
  p.logger->post_from_any_thread(e);
}

}  // namespace

render::RendererConfig renderer_config(const map::BoardRecord& b, const BoardConfig& board) {
  render::RendererConfig config;
  config.board.lower_left_wall_m = Eigen::Vector2d(0.0, b.lower_edge_m);
  config.board.width_m = b.width_m, config.board.height_m = b.height_m;
  config.calibration = render::default_stage_calibration(config.board, board.display_width_px, board.display_height_px);
  config.layout = render::default_overlay_layout(config.board);
  if (auto mode = render::body_over_board_mode(board.body_over_board)) config.body_over_board.mode = *mode;
  config.body_over_board.route_over_body = board.route_over_body;
  return config;
}

tracking::TrackerSettings tracker_settings(const BoardConfig& b) {
  tracking::TrackerSettings ts;
  ts.min_blob_pixels = b.min_blob_pixels;
  ts.presence_on_s = b.presence_on_s;
  ts.presence_off_s = b.presence_off_s;
  ts.zone = {static_cast<float>(b.zone_x_min_m), static_cast<float>(b.zone_x_max_m), static_cast<float>(b.zone_z_min_m),
             static_cast<float>(b.zone_z_max_m)};
  return ts;
}

// After the first frame: decoding the printed map's image (a 17-megapixel PNG for the default
// content, most of a core for ~0.2 s) would compete with the boot's two threads for the cores.
void start_poster_loader(ApplianceParts& p) {
  const std::filesystem::path png = p.guide->content().poster_png;
  if (!p.board.config.show_poster || png.empty()) return;
  p.poster_loader = std::thread([&p, png] {
    auto img = render::read_png_at_most(png.string(), p.board.config.display_width_px);
    if (img) p.poster = std::make_unique<render::Image>(std::move(*img));
  });
}

// After the first frame: the recogniser on its own thread, then its worker, published to the tick.
void start_speech(ApplianceParts& p) {
  if (!p.board.microphone || p.board.config.listen_mode == "off") return;
  p.speech.start(p.guide->content().map.view(), *p.board.microphone, *p.board.clock);
}

Result<std::unique_ptr<Appliance>> Appliance::boot(const ApplianceOptions& options, std::int64_t process_start_ns) {
  auto parts = std::make_unique<ApplianceParts>();
  ApplianceParts& p = *parts;
  p.options = options;
  p.process_start_ns = process_start_ns;
  BootTimer phase(p.report.boot_ms, process_start_ns);
  auto board = load_board_config(options.board);
  if (!board) return board.error();
  p.board.config = std::move(*board);
  p.options.update = merged_update_options(p.board.config.update, options.update);
  start_event_log(p, options);
  if (!p.options.update.data_dir.empty()) {
    auto updates = ApplianceUpdates::open(p.options.update, options.content);
    if (!updates) return updates.error();
    p.updates = std::move(*updates);
  }
  auto content = p.updates ? p.updates->load_boot_content() : load_content(options.content);
  if (!content) return content.error();
  p.boot_content = std::make_unique<Content>(std::move(*content));
  const Content& booted = *p.boot_content;  // the Guide takes it over on the side thread
  if (auto roles = line_roles(p.board.config, booted.map.view()); !roles) return roles.error();
  p.renderer_fit = RendererFit::of(booted);
  // On-site projector calibration (firmware/calibration/): the saved one, after a session when
  // the enter buttons are held, --calibrate asks or the content's board no longer fits it.
  auto calibration = calibration_for_boot(p.board.config, booted,
                                          {options.calibrate, options.fast, options.scenario, options.frames_out,
                                           options.frame_every, p.options.update.data_dir});
  if (!calibration) return calibration.error();
  p.calibration = std::move(*calibration);
  phase.done("config_and_content");
  const BoardOptions board_options{options.fast, options.scenario};
  open_clock_and_notifier(p.board, board_options);
  p.status = std::make_unique<ServiceStatus>(*p.board.notifier);
  p.status->set_content(content_versions_short(booted));
  log_boot(p, booted);
  // Sensors, tracking and the planner are made on a second thread while this one brings up
  // the display and the renderer (GL stays on this thread): the two halves take about as long.
  Status side_status;
  std::thread side([&p, &side_status, &board_options] {
    side_status = open_devices(p.board, board_options);
    if (side_status) side_status = make_runtime(p);
  });
  Status gl_status = open_display(p.board);
  if (gl_status) gl_status = make_renderer(p, booted);
  side.join();
  if (!gl_status) return gl_status.error();
  if (!side_status) return side_status.error();
  if (p.board.checks->delivers_bundles() && (!p.updates || p.options.update.inbox.empty()))
    return make_error(options.scenario.string() +
                      ": the scenario delivers bundles: the appliance needs "
                      "--update-data and an update inbox (--update-inbox or board.toml [update] inbox)");
  p.duration_ns = duration_ns(options, p.board);
  phase.done("backends_runtime_renderer");
  p.report.board = p.board.config.name;
  p.report.device = p.board.display->describe();
  return std::unique_ptr<Appliance>(new Appliance(std::move(parts)));
}

Appliance::Appliance(std::unique_ptr<ApplianceParts> parts) : parts_(std::move(parts)) {}

Appliance::~Appliance() = default;

const Content& Appliance::content() const { return parts_->guide->content(); }

}  // namespace kiosk::firmware
