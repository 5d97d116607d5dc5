// The loop: one tick per period, stage by stage, each timed; the first frame is presented
// before the loop and READY goes to systemd after it. The tick moves data between the Board's
// interfaces, the workers and the Guide; it knows no backend.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <utility>

#include "firmware/appliance_parts.hpp"
#include "firmware/appliance_steps.hpp"
#include "firmware/guide/speech_inputs.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "firmware/loop/ready_gate.hpp"
#include "firmware/report/depth_sensor_watch.hpp"
#include "firmware/service/content_versions.hpp"
#include "hal/clock/monotonic_clock.hpp"

namespace kiosk::firmware {
namespace {

std::atomic<bool> g_stop{false};

std::int64_t real_now_ns() { return hal::MonotonicClock().now_ns(); }

}  // namespace

void request_stop() { g_stop.store(true, std::memory_order_relaxed); }

class TickRunner {
 public:
  explicit TickRunner(ApplianceParts& p) : p_(p) {}

  Status tick(std::int64_t now_ns);
  Status warm_up();
  // Between ticks (on this thread, never inside a counted tick): a content the loader built is
  // taken (an exchange) and its strings go into the renderer's glyph atlas, a few per period.
  void prepare_incoming(std::int64_t now_ns);
  // Between ticks, after a swap: the new content's printed map goes to the GPU.
  void upload_new_poster();
  // True once after the tick that swapped content in (its versions then go to STATUS=).
  bool take_swapped() { return std::exchange(swapped_, false); }
  bool visitor_present() const { return present_; }  // the last tick's (buttons' sensor or tracking)

 private:
  Guide& guide() { return *p_.guide; }
  void swap_content(std::int64_t now_ns);
  void check_health(Status frame);
  void hear(StateInputs& in);
  void light(std::int64_t now_ns);
  Status submit(const render::RenderFrame& frame);

  ApplianceParts& p_;
  Board& board_ = p_.board;
  std::uint64_t tick_ = 0;
  VisitorSnapshot visitor_;
  render::CharacterPose pose_;
  bool listening_ = false;             // the recogniser is told to listen this tick
  std::int64_t attract_since_ns_ = 0;  // clock time of the current attract state's first tick
  int health_ticks_left_ = 0;          // > 0: frames on swapped content still to check
  bool swapped_ = false;
  bool present_ = false;
  std::uint64_t skipped_seen_ = 0;  // the loop's skipped periods the motion has caught up on
};

// An overrun's skipped periods are played by the motion in the next tick, up to this many (a
// stall of seconds is not replayed: each costs a pose stage).
constexpr std::uint64_t kMaxCatchUpPeriods = 8;

// Frames a swapped content must render (finite pose, render and present succeed) to pass.
constexpr int kHealthTicks = 15;
constexpr std::int64_t kPrepareBudgetNs = 3'000'000;

void TickRunner::prepare_incoming(std::int64_t now_ns) {
  if (auto built = p_.updates->take_ready()) {  // a newer one replaces one still waiting
    if (p_.incoming) p_.updates->retire(std::move(p_.incoming));
    p_.incoming = std::move(built);
    p_.incoming_prepared = 0;
    p_.incoming_ready_ns = now_ns;
  }
  if (!p_.incoming) return;
  // A string whose glyphs are in the atlas already costs only its shaping; new glyphs are
  // rasterised. At most kPrepareBudgetNs of each gap (real time), at least one string.
  const std::vector<std::string>& strings = p_.incoming->strings;
  const std::int64_t until = real_now_ns() + kPrepareBudgetNs;
  while (p_.incoming_prepared < strings.size()) {
    p_.renderer->prepare_text(strings[p_.incoming_prepared++]);
    if (real_now_ns() > until) break;
  }
}

void TickRunner::upload_new_poster() {
  if (!p_.poster_next) return;
  p_.poster_uploaded =
      static_cast<bool>(p_.renderer->set_poster(p_.poster_next->rgba, p_.poster_next->width, p_.poster_next->height));
  p_.poster_next.reset();
}

// The one place content changes: at the attract state (never mid-visit), once the new content's
// strings are prepared, the Guide (content, player, scene, voice, buttons, lamps) is exchanged;
// the speech worker is handed the new grammar; the old Guide goes to the loader thread to be
// freed. Pointer exchanges and plain copies into storage of the same size: no allocation.
void TickRunner::swap_content(std::int64_t now_ns) {
  GuideBuild* next = p_.incoming.get();
  if (!next || p_.incoming_prepared < next->strings.size() || guide().machine().state() != GuideState::kAttract) return;
  if (board_.microphone && board_.config.listen_mode != "off" && !p_.speech.settled()) return;
  std::swap(p_.guide, next->guide);  // `next` now holds the old Guide
  guide().lamps().carry_over(next->guide->lamps());
  if (SpeechWorker* w = p_.speech.worker(); w && next->recognizer)
    next->recognizer = w->replace_recognizer(std::move(next->recognizer));
  if (next->poster) p_.poster_next = std::move(next->poster);  // uploaded after this tick
  else p_.poster_uploaded = false;                             // the new content has none
  // From the moment a swap could start (attract began with the build there, or the build came
  // during attract) to this tick; and from the build's arrival.
  const std::int64_t could_since_ns = std::max(attract_since_ns_, p_.incoming_ready_ns);
  p_.updates->swapped(*next, tick_, static_cast<double>(now_ns - could_since_ns) * 1e-9,
                      static_cast<double>(now_ns - p_.incoming_ready_ns) * 1e-9);
  p_.updates->retire(std::move(p_.incoming));
  health_ticks_left_ = kHealthTicks;
  p_.log_observer->set_destination_names(&guide().content().names_en);
  swapped_ = true;
  for (const planner::RouteExplanation& route : guide().content().routes)
    if (route.segments.segments.empty()) {
      p_.updates->swap_health(SwapHealth::route_unplanned);
      health_ticks_left_ = 0;
      return;
    }
}

// The health check after a swap: blobs valid and every route planned were checked by the
// loader (load_content) and at the swap; here the frames: a finite pose, rendered and presented.
void TickRunner::check_health(Status frame) {
  if (health_ticks_left_ <= 0) return;
  SwapHealth failed = SwapHealth::pending;
  if (!frame) failed = SwapHealth::render_failed;
  else if (!guide().pose_finite()) failed = SwapHealth::pose_not_finite;
  if (failed != SwapHealth::pending) {
    p_.updates->swap_health(failed);
    health_ticks_left_ = 0;
  } else if (--health_ticks_left_ == 0) {
    p_.updates->swap_health(SwapHealth::healthy);
  }
}

// The lamps for the state just decided; a lost chip is said once (the backend retries), to
// the event log (a copy into its queue).
void TickRunner::light(std::int64_t now_ns) {
  if (!board_.outputs) return;
  const GuideStateMachine& m = guide().machine();
  if (Status s = guide().lamps().update(*board_.outputs, m.state(), m.wants_speech(), listening_, now_ns); !s) {
    LogEvent e;
    e.kind = LogKind::kBackendError;
    e.tick = tick_;
    e.set_text(s.error().message);
    p_.logger->post(e);
  }
}

// Speech hand-off: tell the worker when to listen, take what it heard.
void TickRunner::hear(StateInputs& in) {
  SpeechWorker* w = p_.speech.worker();
  if (!w) return;
  const GuideStateMachine& m = guide().machine();
  w->set_push_to_talk(guide().buttons().talk_held());
  w->set_presence(in.present);
  // Always listening only while a request makes sense and the guide is not speaking itself
  // (the sim has no echo, a real room does: there is no echo canceller yet).
  const bool always = board_.config.listen_mode == "presence" && m.wants_speech() && m.state() != GuideState::kExplain;
  w->set_always_listening(always);
  w->set_listening_for_answer(m.wants_answer(), m.screen());
  listening_ = guide().buttons().talk_held() || (always && in.present);
  while (auto e = w->poll()) {
    const bool heard = e->kind == SpeechEvent::Kind::heard;
    if (heard || e->kind == SpeechEvent::Kind::answered) take_speech(*e, p_.start_ns, in);
    if (heard || e->kind == SpeechEvent::Kind::rejected)
      p_.observer->request_decided(tick_, heard ? e->destination : -1, e->confidence);
  }
}

Status TickRunner::submit(const render::RenderFrame& frame) {
  if (Status s = board_.display->begin_frame(); !s) return s;
  const hal::DisplaySize size = board_.display->size();
  return p_.renderer->render(frame, {board_.display->framebuffer(), size.width_px, size.height_px});
}

// Every overlay and the poster drawn once (not presented), before the counted ticks.
Status TickRunner::warm_up() { return submit(guide().warm_up_frame(p_.poster_uploaded, pose_)); }

Status TickRunner::tick(std::int64_t now_ns) {
  StageTimer& t = *p_.timer;
  t.begin_tick();
  if (tick_ == 0) attract_since_ns_ = now_ns;
  if (p_.updates) swap_content(now_ns);
  Guide& guide = this->guide();
  StateInputs in;
  in.now_s = static_cast<double>(now_ns - p_.start_ns) * 1e-9;
  guide.buttons().read(*board_.lines, now_ns, in);
  t.end(Stage::kInput);
  visitor_ = p_.visitor->latest();
  board_.checks->tracked(in.now_s, visitor_);
  in.present = guide.buttons().presence() || visitor_.present;
  in.passer_by = !in.present && visitor_.people_seen > 0;
  present_ = in.present;
  t.end(Stage::kTracking);
  hear(in);
  t.end(Stage::kSpeech);
  const GuideState before = guide.machine().state();
  guide.decide(tick_, in, board_.speaker.get(), now_ns);
  if (guide.machine().state() == GuideState::kAttract && before != GuideState::kAttract) attract_since_ns_ = now_ns;
  light(now_ns);
  t.end(Stage::kState);
  guide.plan(tick_, visitor_);
  t.end(Stage::kPlanner);
  const std::uint64_t skipped = p_.loop->skipped_periods();
  guide.pose(visitor_, std::min(skipped - skipped_seen_, kMaxCatchUpPeriods));
  skipped_seen_ = skipped;
  t.end(Stage::kPose);
  guide.speak(board_.speaker.get(), now_ns);
  t.end(Stage::kVoice);
  const bool poster = board_.config.show_poster && p_.poster_uploaded;
  Status drawn = submit(guide.frame(now_ns, guide.buttons().talk_held(), poster, pose_));
  t.end(Stage::kRender);
  if (drawn) drawn = board_.display->present();
  t.end(Stage::kPresent);
  if (health_ticks_left_ > 0) check_health(drawn);  // swapped content on trial: a failure rolls back
  else if (!drawn) return drawn;
  ++tick_;
  return {};
}

namespace {

// After the first frame: the slow parts of boot, then every string and shader made ready.
Status get_ready_for_visitors(ApplianceParts& p, TickRunner& runner) {
  start_poster_loader(p);
  p.guide->voice().start_synthesis({});
  start_speech(p);
  p.guide->prepare_routes();  // deferred by the boot: the first frame needed none of them
  if (p.frames) (void)p.frames->capture(*p.board.display, 0);
  if (p.poster_loader.joinable()) p.poster_loader.join();
  if (p.poster)
    p.poster_uploaded = static_cast<bool>(p.renderer->set_poster(p.poster->rgba, p.poster->width, p.poster->height));
  for (const std::string& text : p.guide->scene().strings()) p.renderer->prepare_text(text);
  return runner.warm_up();
}

// READY=1 once the display has a frame on screen (ReadyGate), with the time in boot_ms and
// the status line; STATUS= follows every change from then on.
void notify_ready_once_shown(ApplianceParts& p, ReadyGate& gate) {
  if (gate.ready() || !gate.poll(*p.board.display, *p.board.notifier, p.status->line())) return;
  p.status->start();
  p.report.boot_ms.emplace_back("ready", static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6);
  LogEvent e;
  e.kind = LogKind::kReady;
  p.logger->post(e);
}

void report_display(ApplianceParts& p) {
  const hal::DisplayStats s = p.board.display->presentation_stats();
  DisplayReport& d = p.report.display;
  d.frames_presented = s.frames_presented;
  d.frames_shown = s.frames_shown;
  d.flips_missed = s.flips_missed;
  d.frames_dropped_outage = s.frames_dropped_outage;
  d.outages = s.outages;
  d.outage_s = static_cast<double>(s.outage_ns) * 1e-9;
  if (s.first_shown_ns >= 0) d.first_shown_ms = static_cast<double>(s.first_shown_ns - p.process_start_ns) * 1e-6;
}

// The depth sensor lost or back (read each tick, allocation-free; the rest only on a change):
// the report counts it, STATUS= says it while it lasts, the event log says when.
void watch_depth(ApplianceParts& p, DepthSensorWatch& watch, std::int64_t now_ns, std::uint64_t tick) {
  const double now_s = static_cast<double>(now_ns - p.start_ns) * 1e-9;
  DepthOutages& outages = p.report.depth_outages;
  if (!watch.observe(*p.board.depth, now_s, outages)) return;
  p.status->set_depth(!watch.down(), outages.last_error);
  LogEvent e;
  e.tick = tick;
  e.kind = watch.down() ? LogKind::kDepthLost : LogKind::kDepthBack;
  e.set_text(outages.last_error);
  e.value = outages.total_s;
  p.logger->post(e);
}

// After each tick, outside the counted part: the guide's state for STATUS= (sent on a change),
// overruns (at most one line per kOverrunLogEvery) and the display's outages, to the event log.
class ServiceWatch {
 public:
  static constexpr std::int64_t kOverrunLogEveryNs = 10'000'000'000;

  void after_tick(ApplianceParts& p, TickRunner& runner, std::uint64_t tick, std::int64_t now_ns) {
    const GuideStateMachine& m = p.guide->machine();
    const int destination = m.destination() >= 0 ? m.destination() : m.confirming();
    if (runner.take_swapped()) p.status->set_content(content_versions_short(p.guide->content()));
    p.status->observe({m.state(), destination, runner.visitor_present()}, [&p](int d) -> std::string_view {
      const auto& names = p.guide->content().names_en;
      return static_cast<std::size_t>(d) < names.size() ? std::string_view(names[static_cast<std::size_t>(d)]) : "";
    });
    overruns(p, tick, now_ns);
    display(p, tick);
  }
  // At the end: overruns not yet said.
  void finish(ApplianceParts& p, std::uint64_t tick) { say_overruns(p, tick); }

 private:
  void overruns(ApplianceParts& p, std::uint64_t tick, std::int64_t now_ns) {
    if (p.loop->overruns() == overruns_said_ || now_ns - last_overrun_log_ns_ < kOverrunLogEveryNs) return;
    last_overrun_log_ns_ = now_ns;
    say_overruns(p, tick);
  }
  void say_overruns(ApplianceParts& p, std::uint64_t tick) {
    const std::uint64_t all = p.loop->overruns();
    if (all == overruns_said_) return;
    LogEvent e;
    e.kind = LogKind::kOverrun;
    e.tick = tick;
    e.a = static_cast<std::int64_t>(all - overruns_said_);
    e.b = static_cast<std::int64_t>(all);
    overruns_said_ = all;
    p.logger->post(e);
  }
  void display(ApplianceParts& p, std::uint64_t tick) {
    const hal::DisplayStats s = p.board.display->presentation_stats();
    LogEvent e;
    e.tick = tick;
    if (s.outages > outages_seen_) {
      outages_seen_ = s.outages;
      display_down_ = true;
      e.kind = LogKind::kDisplayLost;
      e.a = static_cast<std::int64_t>(s.outages);
      p.logger->post(e);
    } else if (display_down_ && s.on_screen) {
      display_down_ = false;
      e.kind = LogKind::kDisplayBack;
      e.value = static_cast<double>(s.outage_ns) * 1e-9;
      p.logger->post(e);
    }
  }

  std::uint64_t overruns_said_ = 0;
  std::int64_t last_overrun_log_ns_ = INT64_MIN / 2;
  std::uint64_t outages_seen_ = 0;
  bool display_down_ = false;
};

void log_end(ApplianceParts& p, std::uint64_t ticks) {
  LogEvent e;
  if (!p.speech.error().empty()) {
    e.kind = LogKind::kBackendError;
    e.set_text("speech: " + p.speech.error());
    p.logger->post(e);
  }
  e = {};
  e.kind = LogKind::kStopping;
  e.tick = ticks;
  e.a = static_cast<std::int64_t>(ticks);
  e.b = static_cast<std::int64_t>(p.report.visits.size());
  p.logger->post(e);
}

void finish_report(ApplianceParts& p, std::uint64_t ticks, double wall_s) {
  RunReport& r = p.report;
  r.ticks = ticks;
  r.overruns = p.loop->overruns();
  r.skipped_periods = p.loop->skipped_periods();
  r.heap_allocations_in_ticks = alloc_counter::count();
  r.log_events_dropped = p.logger->dropped();
  for (std::size_t s = 0; s < kStageCount; ++s) r.stages[s] = p.timer->summary(static_cast<Stage>(s));
  r.tracking_max_us = p.visitor->max_track_us();
  r.tracking_frames = p.visitor->frames();
  const std::int64_t end_ns = p.board.clock->now_ns();
  for (std::size_t i = 0; p.board.outputs && i < p.board.config.outputs.size(); ++i) {
    const LampUse u = p.guide->lamps().use(i, end_ns);
    r.lamps.push_back({p.board.config.outputs[i].name, u.switched_on, static_cast<double>(u.on_ns) * 1e-9});
  }
  r.tracking_truth = p.board.checks->tracking_truth();
  r.sentences_spoken = p.guide->voice().sentences_spoken();
  r.voice_ready = p.guide->voice().ready();
  r.speech_ready = p.speech.ready();
  r.speech_error = p.speech.error();
  report_display(p);
  r.wall_s = wall_s;
  if (p.updates) {
    r.content_swaps = p.updates->swaps();
    r.content_update_json = p.updates->status_json();
  }
}

// With updates: installed content is built on the loader thread and swapped in at attract.
void start_updates(ApplianceParts& p) {
  if (!p.updates) return;
  p.updates->frames_presented();  // the content drew its frames: health check passed
  GuideBuildOptions build;
  build.renderer = &p.renderer_fit;
  build.speech = p.board.microphone && p.board.config.listen_mode != "off";
  build.poster = p.board.config.show_poster;
  p.updates->enable_hot_swap(
      [&p, build](const update::ContentChoice& choice) {
        return build_guide(choice.dir, p.board.config, *p.observer, build);
      },
      [&p](const std::string& line) { p.status->set_update(line); },
      [&p](const std::string& line, bool failed) {
        LogEvent e;
        e.kind = failed ? LogKind::kUpdateFailed : LogKind::kUpdate;
        e.set_text(line);
        p.logger->post_from_any_thread(e);
      });
  p.updates->start_agent();  // then bundles are looked for
  p.status->set_update(p.updates->status_line());
}

}  // namespace

Result<RunReport> Appliance::run() {
  ApplianceParts& p = *parts_;
  Board& board = p.board;
  TickRunner runner(p);
  const auto wall0 = std::chrono::steady_clock::now();
  p.start_ns = board.clock->now_ns();
  const std::int64_t start_ns = p.start_ns;
  if (!board.clock->simulated()) p.visitor->start_worker(*board.clock);
  else if (Status s = p.visitor->run_once(start_ns); !s) return s.error();

  // The first frame, then what visitors need (poster, prepared text, speech), then READY: the
  // service is up when the guide is on the wall (a frame on screen: after this tick, or after a
  // later one while the output is away) and the loop runs. From READY on systemd expects a
  // watchdog ping every half interval, which only the loop sends: READY before the preparation
  // would let a slow boot (a loaded machine: seconds) miss the watchdog.
  if (Status s = runner.tick(start_ns); !s) return s.error();
  p.report.first_frame_ms = static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6;
  p.report.boot_ms.emplace_back("first_frame", p.report.first_frame_ms);
  if (Status s = get_ready_for_visitors(p, runner); !s) return s.error();
  p.report.boot_ms.emplace_back("ready_for_visitors", static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6);
  ReadyGate ready;
  notify_ready_once_shown(p, ready);
  start_updates(p);
  std::uint64_t ticks = 1;
  DepthSensorWatch depth_watch;
  ServiceWatch service_watch;
  const std::int64_t ping_every_ns = board.notifier->watchdog_interval_us() * 500;  // half the interval
  std::int64_t last_ping_ns = 0;
  // The visit's t = 0 (StateInputs::now_s, the script of a scripted board, bundles, --duration)
  // is the loop's first period, when the guide is ready for visitors: on a real clock the first
  // frame and the preparation after it take seconds (a loaded machine: more), and a script
  // counted from before them ran that far ahead of the loop (its presses all came at once while
  // the guide was still greeting). --fast: the same instant.
  p.start_ns = board.clock->now_ns();
  const std::int64_t loop_start_ns = p.start_ns;
  board.checks->script_starts(loop_start_ns);
  if (p.options.on_loop_start) p.options.on_loop_start(loop_start_ns);
  p.loop->start();
  while (!g_stop.load(std::memory_order_relaxed)) {
    const std::int64_t now = p.loop->wait_next();
    if (p.duration_ns > 0 && now - loop_start_ns >= p.duration_ns) break;
    if (board.clock->simulated()) (void)p.visitor->run_once(now);
    {
      alloc_counter::CountedScope counted;
      if (Status s = runner.tick(now); !s) return s.error();
      if (ping_every_ns > 0 && real_now_ns() - last_ping_ns >= ping_every_ns) {
        board.notifier->watchdog();
        last_ping_ns = real_now_ns();
        ++p.report.watchdog_pings;
      }
    }
    notify_ready_once_shown(p, ready);
    watch_depth(p, depth_watch, now, ticks);
    service_watch.after_tick(p, runner, ticks, now);
    if (p.frames) (void)p.frames->capture(*board.display, ticks);
    if (p.updates) {
      runner.upload_new_poster();
      runner.prepare_incoming(now);
      const double now_s = static_cast<double>(now - loop_start_ns) * 1e-9;
      while (const std::filesystem::path* bundle = board.checks->bundle_due(now_s)) p.updates->deliver(*bundle);
    }
    ++ticks;
  }
  depth_watch.finish(*board.depth, static_cast<double>(board.clock->now_ns() - loop_start_ns) * 1e-9,
                     p.report.depth_outages);
  service_watch.finish(p, ticks);
  log_end(p, ticks);
  board.notifier->stopping();
  p.visitor->stop();
  p.speech.stop();
  if (Status s = board.checks->save_recordings(p.options.frames_out); !s)
    std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
  finish_report(p, ticks, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  return p.report;
}

}  // namespace kiosk::firmware
