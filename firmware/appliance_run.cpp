// The loop: one tick per period, stage by stage, each timed; the first frame is presented
// before the loop and READY goes to systemd after it.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>

#include "alloc_counter.hpp"
#include "appliance_parts.hpp"
#include "clock/monotonic_clock.hpp"
#include "planner/route_segments.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_audio.hpp"

namespace kiosk::firmware {
namespace {

std::atomic<bool> g_stop{false};

std::int64_t real_now_ns() { return hal::MonotonicClock().now_ns(); }

// The sim speaker's recording beside the frames, for the video.
void save_voice(ApplianceParts& p) {
  auto* sim_sink = dynamic_cast<hal::sim::SimAudioSink*>(p.speaker.get());
  if (!sim_sink || p.options.frames_out.empty()) return;
  if (Status s = sim_sink->save((p.options.frames_out / "voice.wav").string()); !s)
    std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
}

}  // namespace

void request_stop() { g_stop.store(true, std::memory_order_relaxed); }

class TickRunner {
 public:
  explicit TickRunner(ApplianceParts& p) : p_(p) {}

  Status tick(std::int64_t now_ns);
  Status warm_up();

 private:
  void read_inputs(std::int64_t now_ns, StateInputs& in);
  void apply(const StateActions& actions, std::uint64_t tick, std::int64_t now_ns);
  void start_route(const StateActions& actions, std::uint64_t tick);
  Status draw(std::int64_t now_ns);
  Status submit(const render::RenderFrame& frame);
  void note_progress();
  void check_tracking(double now_s);
  void hear(StateInputs& in);

  ApplianceParts& p_;
  std::uint64_t tick_ = 0;
  VisitorSnapshot visitor_;
};

void TickRunner::read_inputs(std::int64_t now_ns, StateInputs& in) {
  in.now_s = static_cast<double>(now_ns - p_.start_ns) * 1e-9;
  auto raw = p_.lines->poll(now_ns, p_.raw_edges);
  if (raw)
    for (std::size_t i = 0; i < *raw; ++i) p_.debouncer->push(p_.raw_edges[i]);
  const std::size_t n = p_.debouncer->poll(now_ns, p_.clean_edges);
  const LineRoles& r = p_.roles;
  for (std::size_t i = 0; i < n; ++i) {
    const hal::LineEvent& e = p_.clean_edges[i];
    const int line = e.line;
    if (line == r.presence) p_.presence_line = e.active;
    if (line == r.talk) p_.talk_held = e.active;
    if (!e.active) continue;  // buttons act when pressed
    in.up |= line == r.up, in.down |= line == r.down;
    in.select |= line == r.select, in.back |= line == r.back;
    if (line < static_cast<int>(r.destination_of_line.size()) && r.destination_of_line[line] >= 0)
      in.destination_button = r.destination_of_line[line];
  }
}

void TickRunner::apply(const StateActions& a, std::uint64_t tick, std::int64_t now_ns) {
  if (a.stop_route) {
    p_.player->stop_route();
    p_.voice->stop(p_.speaker.get(), now_ns);
  }
  if (!a.motion_state.empty()) (void)p_.player->play_state(a.motion_state);
  if (a.state_changed && p_.report.states.size() < p_.report.states.capacity())
    p_.report.states.push_back({tick, p_.machine->state()});
}

// Planner stage: a new route plans its first leg here (the rest is planned ahead, leg by leg).
void TickRunner::start_route(const StateActions& a, std::uint64_t tick) {
  if (a.start_route_to >= 0) {
    const PlannedRoute& route = p_.content.routes[static_cast<std::size_t>(a.start_route_to)];
    const Eigen::Vector3f at = visitor_.present ? visitor_.position_world() : p_.default_visitor;
    if (!route.segments.segments.empty() && p_.player->start_route(route.segments.segments, at)) {
      if (p_.report.visits.size() < p_.report.visits.capacity())
        p_.report.visits.push_back({a.start_route_to, static_cast<int>(route.legs.size()), 0, false, tick});
      p_.was_explaining = true;
      p_.voice->begin_route(a.start_route_to);
    }
  }
}

// The visit's progress: legs whose tracing has begun, and how far the fingertip stayed from
// each leg while tracing it.
void TickRunner::note_progress() {
  if (p_.report.visits.empty() || !p_.player->explaining()) return;
  Visit& v = p_.report.visits.back();
  const planner::TickOutput& out = p_.player->output();
  if (out.phase != planner::Phase::kTrace || out.leg < 0 || out.leg >= v.legs_total) return;
  v.legs_explained = std::max(v.legs_explained, out.leg + 1);
  if (out.leg >= kMaxLegsReported) return;
  const map::Leg& leg = p_.content.routes[static_cast<std::size_t>(v.destination)].legs[static_cast<std::size_t>(out.leg)];
  const double mm = 1000.0 * planner::distance_to_leg(leg, out.fingertip_world_m);
  LegTrace& t = v.legs[static_cast<std::size_t>(out.leg)];
  ++t.trace_ticks;
  t.distance_sum_mm += mm;
  t.distance_max_mm = std::max(t.distance_max_mm, mm);
}

// Speech hand-off: tell the worker when to listen, take what it heard.
void TickRunner::hear(StateInputs& in) {
  if (!p_.speech_ready.load(std::memory_order_acquire)) return;
  speech::SpeechWorker& w = *p_.speech;
  w.set_push_to_talk(p_.talk_held);
  w.set_presence(in.present);
  // Always listening only while a request makes sense and the guide is not speaking itself
  // (the sim has no echo, a real room does: there is no echo canceller yet).
  w.set_always_listening(p_.board.listen_mode == "presence" && p_.machine->wants_speech() &&
                         p_.machine->state() != GuideState::kExplain);
  while (auto e = w.poll()) {
    if (e->kind == speech::SpeechEvent::Kind::heard) in.heard_destination = e->destination;
    if (e->kind == speech::SpeechEvent::Kind::heard || e->kind == speech::SpeechEvent::Kind::rejected)
      if (p_.report.speech_events.size() < p_.report.speech_events.capacity())
        p_.report.speech_events.push_back({tick_, e->kind == speech::SpeechEvent::Kind::heard ? e->destination : -1,
                                           e->confidence});
  }
}

void TickRunner::check_tracking(double now_s) {
  if (!p_.truth_person || !visitor_.present) return;
  Eigen::Vector2f now_xz, before_xz;
  if (!hal::sim::person_floor_at(*p_.truth_person, now_s, &now_xz) ||
      !hal::sim::person_floor_at(*p_.truth_person, now_s - 0.5, &before_xz) || (now_xz - before_xz).norm() > 0.005f)
    return;
  const double cm = 100.0 * (Eigen::Vector2f(visitor_.x_m, visitor_.z_m) - now_xz).norm();
  TrackingTruth& t = p_.report.tracking_truth;
  ++t.samples;
  t.error_sum_cm += cm;
  t.error_max_cm = std::max(t.error_max_cm, cm);
}

Status TickRunner::draw(std::int64_t now_ns) {
  render::RenderFrame frame;
  const planner::TickOutput& out = p_.player->output();
  const render::CharacterPose pose{out.model_positions_m, out.model_rotations, p_.voice->mouth_open(now_ns)};
  frame.character = &pose;
  frame.show_poster = p_.board.show_poster && p_.poster_uploaded;
  SceneInputs in{p_.machine.get(), &out, p_.player->explaining(), p_.talk_held,
                 p_.voice->ready(), p_.voice->subtitle_leg(), p_.voice->subtitle(now_ns)};
  frame.overlays = p_.scene->scene(in);
  return submit(frame);
}

Status TickRunner::submit(const render::RenderFrame& frame) {
  if (Status s = p_.display->begin_frame(); !s) return s;
  const hal::DisplaySize size = p_.display->size();
  return p_.renderer->render(frame, {p_.display->framebuffer(), size.width_px, size.height_px});
}

// Every overlay and the poster drawn once (not presented), before the counted ticks.
Status TickRunner::warm_up() {
  render::RenderFrame frame;
  const planner::TickOutput& out = p_.player->output();
  const render::CharacterPose pose{out.model_positions_m, out.model_rotations};
  frame.character = &pose;
  frame.show_poster = p_.poster_uploaded;
  frame.overlays = p_.scene->everything();
  return submit(frame);
}

Status TickRunner::tick(std::int64_t now_ns) {
  StageTimer& t = *p_.timer;
  t.begin_tick();
  StateInputs in;
  read_inputs(now_ns, in);
  t.end(Stage::kInput);
  visitor_ = p_.visitor->latest();
  check_tracking(in.now_s);
  in.present = p_.presence_line || visitor_.present;
  in.passer_by = !in.present && visitor_.people_seen > 0;
  t.end(Stage::kTracking);
  hear(in);
  t.end(Stage::kSpeech);
  in.explanation_done = p_.was_explaining && !p_.player->explaining();
  if (in.explanation_done) {
    p_.was_explaining = false;
    if (!p_.report.visits.empty()) p_.report.visits.back().completed = true;
  }
  const StateActions& actions = p_.machine->step(in);
  if (actions.stop_route) p_.was_explaining = false;
  apply(actions, tick_, now_ns);
  t.end(Stage::kState);
  start_route(actions, tick_);
  p_.player->plan_ahead();
  t.end(Stage::kPlanner);
  p_.player->tick(visitor_.present ? visitor_.position_world() : p_.default_visitor);
  note_progress();
  t.end(Stage::kPose);
  p_.voice->update(p_.player->output(), p_.player->explaining(), p_.speaker.get(), now_ns);
  t.end(Stage::kVoice);
  if (Status s = draw(now_ns); !s) return s;
  t.end(Stage::kRender);
  if (Status s = p_.display->present(); !s) return s;
  t.end(Stage::kPresent);
  ++tick_;
  return {};
}

Result<RunReport> Appliance::run() {
  ApplianceParts& p = *parts_;
  TickRunner runner(p);
  const auto wall0 = std::chrono::steady_clock::now();
  p.start_ns = p.clock->now_ns();
  if (!p.clock->simulated()) p.visitor->start_worker(*p.clock);
  else if (Status s = p.visitor->run_once(p.start_ns); !s) return s.error();

  // The first frame, then READY: the service is up when the guide is on the wall.
  if (Status s = runner.tick(p.start_ns); !s) return s.error();
  p.report.first_frame_ms = static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6;
  p.report.boot_ms.emplace_back("first_frame", p.report.first_frame_ms);
  p.notifier->ready("guide on the wall, attract");
  start_poster_loader(p);
  p.voice->start_synthesis({});
  start_speech(p);
  if (p.recorder) (void)p.recorder->capture(*p.display, 0);
  if (p.poster_loader.joinable()) p.poster_loader.join();
  if (p.poster) p.poster_uploaded = static_cast<bool>(p.renderer->set_poster(p.poster->rgba, p.poster->width, p.poster->height));
  for (const std::string& text : p.scene->strings()) p.renderer->prepare_text(text);
  if (Status s = runner.warm_up(); !s) return s.error();
  p.report.boot_ms.emplace_back("ready_for_visitors", static_cast<double>(real_now_ns() - p.process_start_ns) * 1e-6);
  std::uint64_t ticks = 1;
  const std::int64_t ping_every_ns = p.notifier->watchdog_interval_us() * 500;  // half the interval
  p.loop->start();
  while (!g_stop.load(std::memory_order_relaxed)) {
    const std::int64_t now = p.loop->wait_next();
    if (p.duration_ns > 0 && now - p.start_ns >= p.duration_ns) break;
    if (p.clock->simulated()) (void)p.visitor->run_once(now);
    {
      alloc_counter::CountedScope counted;
      if (Status s = runner.tick(now); !s) return s.error();
      if (ping_every_ns > 0 && real_now_ns() - p.last_ping_real_ns >= ping_every_ns) {
        p.notifier->watchdog();
        p.last_ping_real_ns = real_now_ns();
        ++p.report.watchdog_pings;
      }
    }
    if (p.recorder) (void)p.recorder->capture(*p.display, ticks);
    ++ticks;
  }
  p.notifier->stopping();
  p.visitor->stop();
  if (p.speech) p.speech->stop();
  save_voice(p);
  RunReport& r = p.report;
  r.ticks = ticks;
  r.overruns = p.loop->overruns();
  r.skipped_periods = p.loop->skipped_periods();
  r.heap_allocations_in_ticks = alloc_counter::count();
  for (std::size_t s = 0; s < kStageCount; ++s) r.stages[s] = p.timer->summary(static_cast<Stage>(s));
  r.tracking_max_us = p.visitor->max_track_us();
  r.tracking_frames = p.visitor->frames();
  r.sentences_spoken = p.voice->sentences_spoken();
  r.voice_ready = p.voice->ready();
  r.speech_ready = p.speech_ready.load();
  r.speech_error = p.speech_error;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace kiosk::firmware
