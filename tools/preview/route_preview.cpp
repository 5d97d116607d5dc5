#include "route_preview.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "core/wav.hpp"
#include "frame_output.hpp"
#include "gl_stage.hpp"
#include "poster_image.hpp"
#include "route_content.hpp"
#include "route_frames.hpp"
#include "route_overlay.hpp"
#include "route_playback.hpp"
#include "voice_track.hpp"

namespace kiosk::preview {
namespace {

int fail(const Error& e) { return std::fprintf(stderr, "preview: %s\n", e.message.c_str()), 1; }

void report_playback(const RouteContent& c, const Playback& p) {
  std::fprintf(stderr, "%s -> %s: %zu legs", c.from_name().c_str(), c.to_name().c_str(), c.route.legs.size());
  for (const PlayedVariant& v : p.variants) {
    // Where the guide's root went (x along the wall, z out of it): tells "beside the board"
    // from "in front of it" without looking.
    Eigen::Vector3f lo = v.ticks[0].positions_m[0], hi = lo;
    for (const PlayedTick& t : v.ticks) lo = lo.cwiseMin(t.positions_m[0]), hi = hi.cwiseMax(t.positions_m[0]);
    std::fprintf(stderr,
                 "\n  %-13s %.1f s, %zu jumps, root x %.2f..%.2f z %.2f..%.2f m, fingertip %.1f cm from the leg"
                 " while tracing (mean)",
                 std::string(planner::variant_name(v.variant)).c_str(), v.explain_ticks / p.fps, v.jumps, lo.x(),
                 hi.x(), lo.z(), hi.z(), 100 * v.mean_trace_distance_m());
  }
  std::fprintf(stderr, "\n");
  if (c.route.segments.clamped_points > 0)
    std::fprintf(stderr, "preview: %zu leg end(s) lay off the board and were clamped onto its edge\n",
                 c.route.segments.clamped_points);
}

// The ticks to write: every N-th, at most max_frames.
std::vector<std::size_t> ticks_to_write(std::size_t ticks, int every, int max_frames) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < ticks; t += static_cast<std::size_t>(every)) out.push_back(t);
  if (max_frames > 0 && out.size() > static_cast<std::size_t>(max_frames)) out.resize(max_frames);
  return out;
}

// About 12 evenly spaced frame indices out of `count`, first and last included.
std::vector<bool> sheet_picks(std::size_t count, std::size_t want = 12) {
  std::vector<bool> pick(count, false);
  if (count == 0) return pick;
  const std::size_t n = std::min(count, want);
  for (std::size_t k = 0; k < n; ++k) pick[n == 1 ? 0 : k * (count - 1) / (n - 1)] = true;
  return pick;
}

// The legs' English sentences, synthesised before anything plays (the appliance does this on a
// worker thread when a route is chosen); none for --voice none.
Result<voice::UtteranceSet> synthesise_voice(const Options& a, const RouteContent& c) {
  if (a.voice == "none") return voice::UtteranceSet{};
  auto synth = voice::VoiceSynth::create({a.voice, a.rate_wpm, 50});
  if (!synth) return synth.error();
  auto set = synth->synthesise_legs(c.route.legs);
  if (!set) return set.error();
  double audio_s = 0;
  for (const voice::Utterance& u : set->utterances) audio_s += u.duration_s();
  std::fprintf(stderr, "voice %s, %d wpm: %zu sentences, %.1f s of speech, synthesised in %.1f ms (%.4f x real time)\n",
               a.voice.c_str(), a.rate_wpm, set->utterances.size(), audio_s, 1e3 * set->synth_wall_s,
               set->synth_wall_s / std::max(audio_s, 1e-9));
  return set;
}

std::vector<VoiceTrack> place_voice(const voice::UtteranceSet& set, const RouteContent& c, const Playback& p) {
  std::vector<VoiceTrack> tracks;
  if (set.utterances.empty()) return tracks;
  for (const PlayedVariant& v : p.variants) tracks.emplace_back(set, c.route.legs, v, p.fps);
  return tracks;
}

// The voice heard in the video: the full method's (the variants start their legs at different
// ticks; each panel's mouth and subtitles follow its own track).
std::size_t heard_track(const Playback& p) {
  for (std::size_t i = 0; i < p.variants.size(); ++i)
    if (p.variants[i].variant == planner::Variant::kFull) return i;
  return 0;
}

// Plays the route; when a voice runs past the end, plays it again with that much more idle
// after it (the planner is deterministic: the same ticks, more of them at the end).
Result<Playback> play_with_voice(const Options& a, const RouteContent& c, const Eigen::Vector3f& visitor,
                                 const voice::UtteranceSet& set) {
  PlaybackOptions options;
  auto played = play_route(c, a.variants, visitor, options);
  if (!played) return played;
  double end_s = 0;
  for (const VoiceTrack& t : place_voice(set, c, *played)) end_s = std::max(end_s, t.end_s());
  const int over = static_cast<int>(std::ceil((end_s + 0.5) * played->fps)) - static_cast<int>(played->tick_count());
  if (over <= 0) return played;
  options.idle_after_ticks += over;
  return play_route(c, a.variants, visitor, options);
}

void report_voice(std::span<const VoiceTrack> tracks, const Playback& p) {
  if (tracks.empty()) return;
  const VoiceTrack& t = tracks[heard_track(p)];
  std::fprintf(stderr, "voice (%s):", std::string(planner::variant_name(p.variants[heard_track(p)].variant)).c_str());
  for (const PlacedSentence& s : t.sentences())
    std::fprintf(stderr, " leg %d at %.2f s (explained from %.2f s);", s.leg + 1, s.start_s, s.leg_start_s);
  std::fprintf(stderr, " ends at %.2f s of %.2f s\n", t.end_s(), p.tick_count() / p.fps);
}

// DIR/voice.wav: the heard track over the frames written; empty when there is no voice.
Result<std::string> write_voice(const std::string& dir, std::span<const VoiceTrack> tracks, const Playback& p,
                                double video_s) {
  if (tracks.empty()) return std::string();
  const VoiceTrack& t = tracks[heard_track(p)];
  const std::string path = dir + "/voice.wav";
  if (Status s = write_wav_atomic(path, t.rate_hz(), 1, t.mix(video_s)); !s) return s.error();
  return path;
}

}  // namespace

int run_route_preview(const Options& a) {
  if (Status s = prepare_output_folder(a.out); !s) return fail(s.error());
  auto content = load_route(a.motion, a.map, a.from, a.to);
  if (!content) return fail(content.error());
  const map::BoardRecord& board = content->map.view().board();
  const Eigen::Vector3f visitor = visitor_of(a, board);
  auto voice = synthesise_voice(a, *content);
  if (!voice) return fail(voice.error());
  auto played = play_with_voice(a, *content, visitor, *voice);
  if (!played) return fail(played.error());
  report_playback(*content, *played);
  const std::vector<VoiceTrack> voices = place_voice(*voice, *content, *played);
  report_voice(voices, *played);

  // The board spans about a third of the frame's width: a poster up to the frame's width is
  // plenty (mip-mapped from there), and far cheaper to upload than mapc's 100 dpi original.
  const std::string poster_file = poster_path(a);
  auto poster = poster_or_placeholder(poster_file, std::max(256, a.width));
  if (!poster) return fail(poster.error());
  const render::BindPose bind{played->bind_positions_m, played->bind_rotations};
  auto stage = GlStage::open(content->motion.skeleton(), stage_config(a, *content, a.width, a.height), &bind, *poster,
                             a.width, a.height);
  if (!stage) return fail(stage.error());
  RouteOverlay overlay(*content);
  for (const std::string& s : overlay.strings()) stage->renderer().prepare_text(s);

  const auto ticks = ticks_to_write(played->tick_count(), a.every, a.max_frames);
  const auto picks = sheet_picks(ticks.size());
  const std::size_t panels = played->variants.size();
  ContactSheet sheet(panels == 1 ? 4 : 2, std::min(a.width, 320) * static_cast<int>(panels));
  FrameComposer composer(*stage, overlay, visitor, panels);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (Status s = composer.compose(*played, voices, ticks[i]); !s) return fail(s.error());
    if (Status s = render::write_png(frame_path(a.out, static_cast<int>(i)), composer.frame()); !s)
      return fail(s.error());
    if (picks[i]) sheet.add(composer.frame());
    progress(static_cast<int>(i + 1), static_cast<int>(ticks.size()));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (Status s = sheet.write(a.out + "/contact.png"); !s) return fail(s.error());
  const double video_fps = played->fps / a.every;
  auto wav = write_voice(a.out, voices, *played, static_cast<double>(ticks.size()) / video_fps);
  if (!wav) return fail(wav.error());
  auto mp4 = encode_mp4(a.out, video_fps, *wav);
  if (!mp4) return fail(mp4.error());
  std::fprintf(stderr,
               "wrote %zu frames (%zu panel(s) of %dx%d; %.1f frames/s with PNG writing), %s/contact.png%s; "
               "poster %s; %s\n",
               ticks.size(), panels, a.width, a.height, ticks.size() / std::max(seconds, 1e-9), a.out.c_str(),
               wav->empty() ? "" : (" and " + *wav).c_str(), poster_file.empty() ? "placeholder" : poster_file.c_str(),
               mp4->c_str());
  return 0;
}

}  // namespace kiosk::preview
