// Boot: everything the loop needs, in the order that gets a first frame out soonest. Slow,
// optional work (the poster for the sim's wall view) is started on a thread and picked up
// after the first frame.
#include <chrono>
#include <thread>

#include "appliance_parts.hpp"
#include "backends.hpp"
#include "clock/monotonic_clock.hpp"
#include "render/image_io/png_image.hpp"

namespace kiosk::firmware {
namespace {

// Boot phases in ms since process start, for the report.
class BootTimer {
 public:
  BootTimer(std::vector<std::pair<std::string, double>>& out, std::int64_t start_ns) : out_(&out), start_ns_(start_ns) {}
  void done(const char* phase) {
    out_->emplace_back(phase, static_cast<double>(hal::MonotonicClock().now_ns() - start_ns_) * 1e-6);
  }

 private:
  std::vector<std::pair<std::string, double>>* out_;
  std::int64_t start_ns_;
};

LineRoles line_roles(const BoardConfig& board, const Content& content) {
  LineRoles r;
  r.up = board.line_index("up"), r.down = board.line_index("down");
  r.select = board.line_index("select"), r.back = board.line_index("back");
  r.talk = board.line_index("talk"), r.presence = board.line_index("presence");
  const map::MapView& map = content.map.view();
  for (const InputLineConfig& line : board.lines) {
    int dest = -1;
    if (line.name.rfind("dest:", 0) == 0)
      for (std::uint32_t d = 0; d < map.destinations().size(); ++d)
        if (map.text(map.destinations()[d].id) == std::string_view(line.name).substr(5)) dest = static_cast<int>(d);
    r.destination_of_line.push_back(dest);
  }
  return r;
}

Status check_roles(const BoardConfig& board, const LineRoles& r) {
  for (std::size_t i = 0; i < board.lines.size(); ++i)
    if (board.lines[i].name.rfind("dest:", 0) == 0 && r.destination_of_line[i] < 0)
      return make_error(board.source.string() + ": input line \"" + board.lines[i].name + "\": no such destination in the map");
  const bool list_buttons = r.select >= 0 && (r.up >= 0 || r.down >= 0);
  bool dest_buttons = false;
  for (int d : r.destination_of_line) dest_buttons = dest_buttons || d >= 0;
  if (!list_buttons && !dest_buttons)
    return make_error(board.source.string() + ": input lines: a visitor could not choose anything (give up/down/select or dest:<id> lines)");
  return {};
}

planner::Variant variant_of(const std::string& name) {
  if (name == "ik-only") return planner::Variant::kIkOnly;
  if (name == "no-correction") return planner::Variant::kNoCorrection;
  return planner::Variant::kFull;
}

render::RendererConfig renderer_config(const map::BoardRecord& b, const BoardConfig& board) {
  render::RendererConfig config;
  config.board.lower_left_wall_m = Eigen::Vector2d(0.0, b.lower_edge_m);
  config.board.width_m = b.width_m, config.board.height_m = b.height_m;
  config.calibration = render::default_stage_calibration(config.board, board.display_width_px, board.display_height_px);
  config.layout = render::default_overlay_layout(config.board);
  return config;
}

Status make_runtime(ApplianceParts& p) {
  std::vector<std::int64_t> debounce_ns;
  for (const InputLineConfig& l : p.board.lines) debounce_ns.push_back(static_cast<std::int64_t>(l.debounce_ms * 1e6));
  p.debouncer = std::make_unique<input::Debouncer>(debounce_ns);

  tracking::TrackerSettings ts;
  ts.min_blob_pixels = p.board.min_blob_pixels;
  ts.presence_on_s = p.board.presence_on_s;
  ts.presence_off_s = p.board.presence_off_s;
  ts.zone = {static_cast<float>(p.board.zone_x_min_m), static_cast<float>(p.board.zone_x_max_m),
             static_cast<float>(p.board.zone_z_min_m), static_cast<float>(p.board.zone_z_max_m)};
  auto feed = VisitorFeed::create(*p.depth, ts);
  if (!feed) return feed.error();
  p.visitor = std::move(*feed);

  planner::PlayerSettings settings;
  settings.variant = variant_of(p.board.variant);
  auto player = planner::GuidePlayer::create(p.content.motion, settings);
  if (!player) return player.error();
  p.player = std::move(*player);

  StateTimings timings{p.board.greet_s, p.board.select_timeout_s, p.board.confirm_timeout_s, p.board.farewell_s};
  p.machine = std::make_unique<GuideStateMachine>(timings, static_cast<int>(p.content.routes.size()));
  p.scene = std::make_unique<GuideScene>(p.content);
  p.voice = std::make_unique<GuideVoice>(p.content);

  const double period_us = 1e6 / p.board.fps;
  // Budgets per stage (µs): the whole tick must fit in budget_share of the period.
  std::array<double, kStageCount> budgets{500, 200, 200, 200, 4000, 1500, 2000, period_us * 0.6, 5000};
  p.timer = std::make_unique<StageTimer>(16384, budgets);
  p.loop = std::make_unique<TickLoop>(*p.clock, static_cast<std::int64_t>(1e9 / p.board.fps));
  p.report.states.reserve(4096);
  p.report.visits.reserve(1024);
  p.report.speech_events.reserve(1024);
  return {};
}

Status make_renderer(ApplianceParts& p) {
  if (Status s = p.display->begin_frame(); !s) return s;
  auto renderer = render::Renderer::create(p.content.motion.skeleton(), renderer_config(p.content.map.view().board(), p.board));
  if (!renderer) return renderer.error();
  p.renderer = std::move(*renderer);
  // The first frame (attract) shows no text but the marker label; the rest of the strings
  // are rasterised after it (Appliance::run), before the first counted tick.
  p.renderer->prepare_text("You are here");
  if (!p.options.frames_out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(p.options.frames_out, ec);
    if (ec) return make_error(p.options.frames_out.string() + ": " + ec.message());
    p.recorder = std::make_unique<FrameRecorder>(p.options.frames_out, p.options.frame_every, p.display->size());
  }
  return {};
}

}  // namespace

// After the first frame: decoding the printed map's image (a 17-megapixel PNG for the default
// content, most of a core for ~0.2 s) would compete with the boot's two threads for the cores.
void start_poster_loader(ApplianceParts& p) {
  if (!p.board.show_poster || p.content.poster_png.empty()) return;
  p.poster_loader = std::thread([&p] {
    auto img = render::read_png_at_most(p.content.poster_png.string(), p.board.display_width_px);
    if (img) p.poster = std::make_unique<render::Image>(std::move(*img));
  });
}

// After the first frame: the recogniser on its own thread, then its worker, published to the tick.
void start_speech(ApplianceParts& p) {
  if (!p.microphone || p.board.listen_mode == "off") return;
  p.speech_boot = std::thread([&p] {
    auto recognizer = speech::Recognizer::create({}, speech::destination_speech(p.content.map.view()));
    if (!recognizer) {
      p.speech_error = recognizer.error().message;
      return;
    }
    p.speech = std::make_unique<speech::SpeechWorker>(std::move(*recognizer), *p.microphone, *p.clock);
    if (Status s = p.speech->start(); !s) {
      p.speech_error = s.error().message;
      return;
    }
    p.speech_ready.store(true, std::memory_order_release);
  });
}

Result<std::unique_ptr<Appliance>> Appliance::boot(const ApplianceOptions& options, std::int64_t process_start_ns) {
  auto parts = std::make_unique<ApplianceParts>();
  ApplianceParts& p = *parts;
  p.options = options;
  p.process_start_ns = process_start_ns;
  BootTimer phase(p.report.boot_ms, process_start_ns);
  auto board = load_board_config(options.board);
  if (!board) return board.error();
  p.board = std::move(*board);
  auto content = load_content(options.content);
  if (!content) return content.error();
  p.content = std::move(*content);
  p.roles = line_roles(p.board, p.content);
  if (Status s = check_roles(p.board, p.roles); !s) return s.error();
  phase.done("config_and_content");
  open_clock_and_notifier(p);
  // Sensors, tracking and the planner are made on a second thread while this one brings up
  // the display and the renderer (GL stays on this thread): the two halves take about as long.
  Status side_status;
  std::thread side([&p, &side_status] {
    side_status = open_sensors_and_sound(p);
    if (side_status) side_status = make_runtime(p);
  });
  Status gl_status = open_display(p);
  if (gl_status) gl_status = make_renderer(p);
  side.join();
  if (!gl_status) return gl_status.error();
  if (!side_status) return side_status.error();
  phase.done("backends_runtime_renderer");
  p.report.board = p.board.name;
  p.report.device = p.display->describe();
  return std::unique_ptr<Appliance>(new Appliance(std::move(parts)));
}

Appliance::Appliance(std::unique_ptr<ApplianceParts> parts) : parts_(std::move(parts)) {}

Appliance::~Appliance() = default;

const Content& Appliance::content() const { return parts_->content; }

}  // namespace kiosk::firmware
