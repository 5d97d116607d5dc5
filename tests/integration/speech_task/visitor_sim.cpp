#include "visitor_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <random>

#include "audio/resampler.hpp"
#include "echo_path.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "voice/espeak_engine.hpp"

namespace kiosk::speech::sim {

namespace {

using firmware::GuideState;
using firmware::GuideStateMachine;
using firmware::SpokenAnswer;
using firmware::StateInputs;

constexpr int kRate = 16000;
constexpr std::size_t kChunk = 160;
constexpr std::int64_t kNsPerSample = 1'000'000'000 / kRate;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

// Carriers as visitors say them (none of them the tune split's three); {} is the name.
constexpr const char* kCarriers[] = {"where is the {}",          "how do I get to the {}",     "the {}, please",
                                     "I am looking for the {}",  "excuse me, where is the {}", "can you show me the {}",
                                     "I'd like to go to the {}", "take me to the {}"};
constexpr const char* kYes[] = {"yes", "yes please", "that's right", "okay", "yeah", "correct"};
constexpr const char* kNo[] = {"no", "no, that's wrong", "wrong", "no"};
constexpr const char* kPick[3][3] = {{"one", "number one", "the first one"},
                                     {"two", "number two", "the second one"},
                                     {"three", "number three", "the third one"}};
constexpr const char* kOrdinal[] = {"one", "two", "three"};

std::string fill(const char* carrier, const std::string& name) {
  std::string s(carrier);
  return s.replace(s.find("{}"), 2, name);
}

template <std::size_t N>
const char* pick_of(const char* const (&list)[N], int k) {
  return list[std::size_t(k) % N];
}

// Synthesised sounds at 16 kHz, made once per (voice, speed, text).
class Voices {
 public:
  Result<const std::vector<std::int16_t>*> say(const std::string& voice, int wpm, const std::string& text) {
    const std::string key = voice + "|" + std::to_string(wpm) + "|" + text;
    if (auto it = cache_.find(key); it != cache_.end()) return &it->second;
    voice::EspeakOutput out;
    if (Status s = voice::espeak_synthesise({voice, wpm, 50}, text, out); !s)
      return make_error("espeak-ng voice " + voice + " saying '" + text + "': " + s.error().message);
    auto pcm = audio::resample(out.samples, out.rate_hz, kRate);
    if (!pcm) return pcm.error();
    return &(cache_[key] = std::move(*pcm));
  }

 private:
  std::map<std::string, std::vector<std::int16_t>> cache_;
};

// What the guide says about the screen: a greeting, "sorry?", the candidates (the visitor
// answers it, perhaps before it has finished).
std::string prompt_text(const GuideStateMachine& m, std::span<const DestinationSpeech> d, int utterances) {
  if (m.state() == GuideState::kSelect)
    return utterances == 0 ? "Hello! Where would you like to go?" : "Sorry, where would you like to go?";
  if (m.state() != GuideState::kConfirm) return {};
  if (!m.choosing()) return d[std::size_t(m.confirming())].texts[0] + "? Please say yes or no.";
  std::string s = "Did you mean";
  for (int i = 0; i < m.candidate_count(); ++i)
    s += std::string(i ? "; " : ": ") + kOrdinal[i] + ", " + d[std::size_t(m.candidate(i))].texts[0];
  return s + "?";
}

// What the firmware's take_speech() gives the machine (speech_inputs.hpp), from a result and
// the screen the tick showed when that speech began (the worker latches it).
StateInputs inputs_of(const RecognitionResult& r, double now_s, std::uint32_t screen) {
  StateInputs in;
  in.heard_screen = screen;
  in.heard_confidence = r.confidence;
  in.heard_playback_share = r.playback_share;
  in.now_s = now_s;
  in.present = true;
  for (const Candidate& c : r.candidates.view()) in.heard_candidates[in.heard_candidate_count++] = c.destination;
  switch (r.answer) {
    case AnswerKind::yes:
      in.heard_answer = SpokenAnswer::yes;
      break;
    case AnswerKind::no:
      in.heard_answer = SpokenAnswer::no;
      break;
    case AnswerKind::pick:
      in.heard_answer = SpokenAnswer::pick;
      break;
    case AnswerKind::none:
      break;
  }
  in.heard_pick = r.pick;
  in.heard_speech_start_s = double(r.speech_start_ns) * 1e-9;
  return in;
}

struct Visit {
  Recognizer& recognizer;
  audio::EchoCanceller& canceller;
  std::span<const DestinationSpeech> destinations;
  const Visitor& visitor;
  const SimConfig& config;
  Voices& voices;
  std::int64_t& stream_ns;
  TaskScore& score;
  std::mt19937 noise_rng;
  GuideStateMachine machine;
  VisitOutcome out;
  std::vector<RecognitionResult> results;
  double first_word_s = -1;
  std::uint32_t utterance_screen = 0;  // machine.screen() when the current speech began

  double now_s() const { return double(stream_ns) * 1e-9; }

  // The visitor's next words for what the screen shows, or "" (done or giving up).
  std::string next_words() {
    const std::string& name = destinations[std::size_t(out.target)].texts[0];
    const int k = visitor.style + out.utterances;
    if (machine.state() == GuideState::kSelect) {
      if (out.turns >= config.max_turns) return {};
      ++out.turns;
      return fill(kCarriers[std::size_t(visitor.style * 3 + out.turns - 1) % std::size(kCarriers)], name);
    }
    if (machine.state() != GuideState::kConfirm) return {};
    if (machine.choosing()) {
      for (int i = 0; i < machine.candidate_count(); ++i)
        if (machine.candidate(i) == out.target) return kPick[i][std::size_t(k) % 3];
      return pick_of(kNo, k);
    }
    if (machine.confirming() == out.target) return pick_of(kYes, k);
    if (visitor.style % 2 == 1 && out.turns < config.max_turns) {  // the correction names it
      ++out.turns;
      return "no, the " + name;
    }
    return pick_of(kNo, k);
  }

  void apply(const RecognitionResult& r, double speech_end_s) {
    score.latency_ms.push_back(std::max(0.0, double(r.decided_ns) * 1e-6 - speech_end_s * 1e3) +
                               double(r.final_decode_ns) * 1e-6);
    char detail[160];
    std::snprintf(detail, sizeof detail, "at %.2f-%.2f s, screen %u (now %u), confidence %.2f, playback %.2f",
                  double(r.speech_start_ns) * 1e-9, double(r.decided_ns) * 1e-9, utterance_screen, machine.screen(),
                  double(r.confidence), double(r.playback_share));
    out.log.push_back("  heard '" + r.text + "' (" + std::to_string(r.candidates.count) + " candidates, answer " +
                      std::string(answer_name(r.answer)) + ") " + detail);
    const firmware::StateActions& a = machine.step(inputs_of(r, double(r.decided_ns) * 1e-9, utterance_screen));
    if (a.start_route_to >= 0) {
      out.explained = a.start_route_to;
      out.seconds = double(r.decided_ns) * 1e-9 - first_word_s + double(r.final_decode_ns) * 1e-9;
    }
  }

  // One utterance, the guide's prompt before it (echoing), noise all along; fed in 10 ms
  // chunks through the canceller into the recognizer; what it heard goes to the machine.
  Status speak(const std::string& words) {
    auto speech = voices.say(visitor.voice, visitor.rate_wpm, words);
    if (!speech) return speech.error();
    const std::string prompt = prompt_text(machine, destinations, out.utterances);
    std::vector<std::int16_t> guide;
    if (!prompt.empty()) {
      auto p = voices.say(config.guide_voice, 175, prompt);
      if (!p) return p.error();
      guide = **p;
    }
    const std::size_t lead = guide.empty()
                                 ? kRate * 3 / 10
                                 : std::size_t(std::max(0.3 * kRate, double(guide.size()) - config.barge_in_s * kRate));
    const std::size_t total = std::max(guide.size(), lead + (*speech)->size()) + kRate;
    std::vector<double> mic(total, 0.0);
    std::normal_distribution<double> white(0.0, 1.0);
    double low = 0;
    for (double& x : mic) {  // white plus a low rumble, as a hall sounds
      low = 0.98 * low + 0.2 * white(noise_rng);
      x = visitor.noise_rms * (0.5 * white(noise_rng) + 0.8 * low);
    }
    for (std::size_t i = 0; i < (*speech)->size(); ++i) mic[lead + i] += (**speech)[i];
    std::vector<std::int16_t> reference(total, 0);
    std::copy(guide.begin(), guide.end(), reference.begin());
    if (config.echo && !guide.empty()) {
      audio::testing::EchoPath path;
      path.gain = config.echo_gain;
      path.noise = 0;
      const std::vector<double> echo = audio::testing::echo_of(reference, path);
      for (std::size_t i = 0; i < total; ++i) mic[i] += echo[i];
    }
    const std::vector<std::int16_t> pcm = audio::testing::to_pcm(mic);
    const double start_s = now_s();
    if (first_word_s < 0) first_word_s = start_s + double(lead) / kRate;
    const double speech_end_s = start_s + double(lead + (*speech)->size()) / kRate;
    out.log.push_back("says '" + words + "'" + (prompt.empty() ? "" : " over '" + prompt + "'"));
    recognizer.listen_for(machine.wants_answer() ? Listening::answer : Listening::request);
    std::vector<std::int16_t> clean(kChunk);
    double echo_in = 0, echo_left = 0;
    for (std::size_t at = 0; at + kChunk <= total && out.explained < 0; at += kChunk) {
      const auto mic_chunk = std::span(pcm).subspan(at, kChunk);
      const double c0 = thread_cpu_s();
      if (config.cancel_echo) {
        if (Status s = canceller.process(mic_chunk, std::span(reference).subspan(at, kChunk), clean); !s) return s;
      } else {
        std::copy(mic_chunk.begin(), mic_chunk.end(), clean.begin());
      }
      score.canceller_cpu_s += thread_cpu_s() - c0;
      if (at + kChunk <= lead && !guide.empty()) {
        for (std::size_t i = 0; i < kChunk; ++i)
          echo_in += double(mic_chunk[i]) * mic_chunk[i], echo_left += double(clean[i]) * clean[i];
      }
      results.clear();
      if (!recognizer.in_speech()) utterance_screen = machine.screen();
      recognizer.note_playback(std::span(reference).subspan(at, kChunk), stream_ns);
      recognizer.feed(clean, stream_ns, results);
      stream_ns += std::int64_t(kChunk) * kNsPerSample;
      for (const RecognitionResult& r : results) apply(r, speech_end_s);
      // The next prompt would start now: the machine changed what the screen shows.
      recognizer.listen_for(machine.wants_answer() ? Listening::answer : Listening::request);
    }
    if (auto r = recognizer.finish(); r && out.explained < 0) apply(*r, speech_end_s);
    if (echo_in > 0)
      out.log.push_back("  echo attenuated " + std::to_string(10 * std::log10(echo_in / std::max(1.0, echo_left))) +
                        " dB");
    score.audio_s += double(total) / kRate;
    ++out.utterances;
    return {};
  }

  Status run() {
    StateInputs in;
    in.present = true;
    in.now_s = now_s();
    machine.step(in);  // greet
    in.now_s += 3.1;
    machine.step(in);  // the list
    while (out.explained < 0 && out.utterances < config.max_utterances) {
      const std::string words = next_words();
      if (words.empty()) break;
      if (Status s = speak(words); !s) return s;
    }
    return {};
  }
};

}  // namespace

double TaskScore::latency_percentile_ms(double p) const {
  if (latency_ms.empty()) return 0;
  std::vector<double> v = latency_ms;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

void TaskScore::add(const VisitOutcome& v) {
  ++visits;
  right += v.right();
  right_within_2 += v.right() && v.turns <= 2;
  wrong += v.wrong();
  turns_sum += v.turns;
  utterances_sum += v.utterances;
  if (v.right()) seconds_sum += v.seconds;
}

Result<TaskScore> run_visits(Recognizer& recognizer, audio::EchoCanceller& canceller,
                             std::span<const DestinationSpeech> destinations, std::span<const Visitor> visitors,
                             std::span<const std::int32_t> targets, const SimConfig& config,
                             std::vector<VisitOutcome>* outcomes) {
  TaskScore score;
  Voices voices;
  std::int64_t stream_ns = 0;
  const double cpu0 = recognizer.cpu_seconds();
  for (const Visitor& v : visitors) {
    for (std::int32_t target : targets) {
      if (target < 0 || std::size_t(target) >= destinations.size())
        return make_error("visitor sim: no destination " + std::to_string(target));
      Visit visit{recognizer,
                  canceller,
                  destinations,
                  v,
                  config,
                  voices,
                  stream_ns,
                  score,
                  std::mt19937(std::uint32_t(target * 7919 + v.style * 104729 + v.rate_wpm)),
                  GuideStateMachine(firmware::StateTimings{}, int(destinations.size())),
                  {},
                  {},
                  -1};
      visit.out.target = target;
      if (Status s = visit.run(); !s) return s.error();
      score.add(visit.out);
      if (outcomes) outcomes->push_back(std::move(visit.out));
      stream_ns += 2'000'000'000;  // the next visitor comes a little later
    }
  }
  score.recognizer_cpu_s = recognizer.cpu_seconds() - cpu0;
  return score;
}

std::vector<Visitor> tuned_visitors() { return {{"en-us", 175, 200, 0}, {"en-us+f3", 140, 400, 1}}; }

std::vector<Visitor> held_visitors() {
  return {{"en", 160, 300, 0},       {"en-us+m7", 190, 300, 1},
          {"en-us+f4", 130, 500, 2}, {"en-gb-scotland", 160, 300, 3},
          {"en-029", 160, 400, 4},   {"en-gb-x-gbclan", 175, 300, 5},
          {"en-us-nyc", 150, 400, 6}};
}

std::vector<Visitor> reduced_held_visitors() { return {{"en-us+m7", 160, 300, 1}, {"en-gb-scotland", 160, 300, 2}}; }

}  // namespace kiosk::speech::sim
