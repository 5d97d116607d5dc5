// The loop: one tick per period, stage by stage, each timed; the first frame is presented
// before the loop and READY goes to systemd after it. The tick moves data between the Board's
// interfaces, the workers and the Guide; it knows no backend.
#include <atomic>
#include <chrono>
#include <cstdio>

#include "firmware/appliance_parts.hpp"
#include "firmware/appliance_steps.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "firmware/report/depth_sensor_watch.hpp"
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

 private:
  void hear(StateInputs& in);
  void light(std::int64_t now_ns);
  Status submit(const render::RenderFrame& frame);

  ApplianceParts& p_;
  Board& board_ = p_.board;
  Guide& guide_ = *p_.guide;
  std::uint64_t tick_ = 0;
  VisitorSnapshot visitor_;
  render::CharacterPose pose_;
  bool listening_ = false;  // the recogniser is told to listen this tick
};

// The lamps for the state just decided; a lost chip is said once (the backend retries).
void TickRunner::light(std::int64_t now_ns) {
  if (!board_.outputs) return;
  const GuideStateMachine& m = guide_.machine();
  if (Status s = p_.lamps->update(*board_.outputs, m.state(), m.wants_speech(), listening_, now_ns); !s)
    std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
}

// Speech hand-off: tell the worker when to listen, take what it heard.
void TickRunner::hear(StateInputs& in) {
  SpeechWorker* w = p_.speech.worker();
  if (!w) return;
  const GuideStateMachine& m = guide_.machine();
  w->set_push_to_talk(p_.buttons->talk_held());
  w->set_presence(in.present);
  // Always listening only while a request makes sense and the guide is not speaking itself
  // (the sim has no echo, a real room does: there is no echo canceller yet).
  const bool always = board_.config.listen_mode == "presence" && m.wants_speech() && m.state() != GuideState::kExplain;
  w->set_always_listening(always);
  listening_ = p_.buttons->talk_held() || (always && in.present);
  while (auto e = w->poll()) {
    const bool heard = e->kind == SpeechEvent::Kind::heard;
    if (heard) in.heard_destination = e->destination;
    if (heard || e->kind == SpeechEvent::Kind::rejected)
      p_.recorder.request_decided(tick_, heard ? e->destination : -1, e->confidence);
  }
}

Status TickRunner::submit(const render::RenderFrame& frame) {
  if (Status s = board_.display->begin_frame(); !s) return s;
  const hal::DisplaySize size = board_.display->size();
  return p_.renderer->render(frame, {board_.display->framebuffer(), size.width_px, size.height_px});
}

// Every overlay and the poster drawn once (not presented), before the counted ticks.
Status TickRunner::warm_up() { return submit(guide_.warm_up_frame(p_.poster_uploaded, pose_)); }

Status TickRunner::tick(std::int64_t now_ns) {
  StageTimer& t = *p_.timer;
  t.begin_tick();
  StateInputs in;
  in.now_s = static_cast<double>(now_ns - p_.start_ns) * 1e-9;
  p_.buttons->read(*board_.lines, now_ns, in);
  t.end(Stage::kInput);
  visitor_ = p_.visitor->latest();
  board_.checks->tracked(in.now_s, visitor_);
  in.present = p_.buttons->presence() || visitor_.present;
  in.passer_by = !in.present && visitor_.people_seen > 0;
  t.end(Stage::kTracking);
  hear(in);
  t.end(Stage::kSpeech);
  guide_.decide(tick_, in, board_.speaker.get(), now_ns);
  light(now_ns);
  t.end(Stage::kState);
  guide_.plan(tick_, visitor_);
  t.end(Stage::kPlanner);
  guide_.pose(visitor_);
  t.end(Stage::kPose);
  guide_.speak(board_.speaker.get(), now_ns);
  t.end(Stage::kVoice);
  const bool poster = board_.config.show_poster && p_.poster_uploaded;
  if (Status s = submit(guide_.frame(now_ns, p_.buttons->talk_held(), poster, pose_)); !s) return s;
  t.end(Stage::kRender);
  if (Status s = board_.display->present(); !s) return s;
  t.end(Stage::kPresent);
  ++tick_;
  return {};
}

namespace {

// After the first frame: the slow parts of boot, then every string and shader made ready.
Status get_ready_for_visitors(ApplianceParts& p, TickRunner& runner) {
  start_poster_loader(p);
  p.guide->voice().start_synthesis({});
  start_speech(p);
  if (p.frames) (void)p.frames->capture(*p.board.display, 0);
  if (p.poster_loader.joinable()) p.poster_loader.join();
  if (p.poster)
    p.poster_uploaded = static_cast<bool>(p.renderer->set_poster(p.poster->rgba, p.poster->width, p.poster->height));
  for (const std::string& text : p.guide->scene().strings()) p.renderer->prepare_text(text);
  return runner.warm_up();
}

// The depth sensor lost or back (read each tick, allocation-free; the rest only on a change):
// the report counts it, STATUS= says it while it lasts, stderr logs it.
void watch_depth(ApplianceParts& p, DepthSensorWatch& watch, std::int64_t now_ns) {
  const double now_s = static_cast<double>(now_ns - p.start_ns) * 1e-9;
  DepthOutages& outages = p.report.depth_outages;
  if (!watch.observe(*p.board.depth, now_s, outages)) return;
  const std::string usual = p.updates ? p.updates->status_line() : std::string("guide on the wall");
  p.board.notifier->status(depth_status_line(watch, outages, usual));
  if (watch.down()) std::fprintf(stderr, "guide-appliance: depth sensor lost: %s\n", outages.last_error.c_str());
  else std::fprintf(stderr, "guide-appliance: depth sensor back after %.1f s down in all\n", outages.total_s);
}

void finish_report(ApplianceParts& p, std::uint64_t ticks, double wall_s) {
  RunReport& r = p.report;
  r.ticks = ticks;
  r.overruns = p.loop->overruns();
  r.skipped_periods = p.loop->skipped_periods();
  r.heap_allocations_in_ticks = alloc_counter::count();
  for (std::size_t s = 0; s < kStageCount; ++s) r.stages[s] = p.timer->summary(static_cast<Stage>(s));
  r.tracking_max_us = p.visitor->max_track_us();
  r.tracking_frames = p.visitor->frames();
  const std::int64_t end_ns = p.board.clock->now_ns();
  for (std::size_t i = 0; p.board.outputs && i < p.board.config.outputs.size(); ++i) {
    const LampUse u = p.lamps->use(i, end_ns);
    r.lamps.push_back({p.board.config.outputs[i].name, u.switched_on, static_cast<double>(u.on_ns) * 1e-9});
  }
  r.tracking_truth = p.board.checks->tracking_truth();
  r.sentences_spoken = p.guide->voice().sentences_spoken();
  r.voice_ready = p.guide->voice().ready();
  r.speech_ready = p.speech.ready();
  r.speech_error = p.speech.error();
  r.wall_s = wall_s;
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

  // The first frame, then READY: the service is up when the guide is on the wall.
  if (Status s = runner.tick(start_ns); !s) return s.error();
  p.report.first_frame_ms = static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6;
  p.report.boot_ms.emplace_back("first_frame", p.report.first_frame_ms);
  board.notifier->ready("guide on the wall, attract");
  if (Status s = get_ready_for_visitors(p, runner); !s) return s.error();
  p.report.boot_ms.emplace_back("ready_for_visitors", static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6);
  if (p.updates) {  // the content drew its frames: health check passed; then bundles are looked for
    p.updates->frames_presented();
    p.updates->start_agent();
    board.notifier->status(p.updates->status_line());
  }
  std::uint64_t ticks = 1;
  DepthSensorWatch depth_watch;
  const std::int64_t ping_every_ns = board.notifier->watchdog_interval_us() * 500;  // half the interval
  std::int64_t last_ping_ns = 0;
  p.loop->start();
  while (!g_stop.load(std::memory_order_relaxed)) {
    const std::int64_t now = p.loop->wait_next();
    if (p.duration_ns > 0 && now - start_ns >= p.duration_ns) break;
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
    watch_depth(p, depth_watch, now);
    if (p.frames) (void)p.frames->capture(*board.display, ticks);
    ++ticks;
  }
  depth_watch.finish(*board.depth, static_cast<double>(board.clock->now_ns() - start_ns) * 1e-9,
                     p.report.depth_outages);
  board.notifier->stopping();
  p.visitor->stop();
  p.speech.stop();
  if (Status s = board.checks->save_recordings(p.options.frames_out); !s)
    std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
  finish_report(p, ticks, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  return p.report;
}

}  // namespace kiosk::firmware
