#include "speech/recognizer.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace kiosk::speech {

namespace {

constexpr std::int64_t kNsPerSample = 1'000'000'000 / 16000;
// 10 ms (one frame): how often the detector is asked. 20 ms chunks added up to 20 ms to the
// end-of-speech latency.
constexpr std::size_t kChunkSamples = 160;
constexpr std::int32_t kMsPerFrame = 10;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::int64_t thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

}  // namespace

Result<std::unique_ptr<Recognizer>> Recognizer::create(const RecognizerConfig& config,
                                                       std::span<const DestinationSpeech> destinations) {
  auto words = SphinxDecoder::create(config);
  if (!words) return words.error();
  SphinxDecoder& w = **words;
  auto grammar = build_grammar(
      destinations, [&w](const std::string& word) { return w.lookup(word); }, config.grammar);
  if (!grammar) return grammar.error();
  auto answers = build_answer_grammar(
      *grammar, [&w](const std::string& word) { return w.lookup(word); }, config.grammar);
  if (!answers) return answers.error();
  if (Status s = w.load_grammar(*grammar, answers->jsgf); !s) return s.error();
  return std::unique_ptr<Recognizer>(
      new Recognizer(std::move(*words), std::move(*grammar), std::move(*answers), config));
}

Recognizer::Recognizer(std::unique_ptr<SphinxDecoder> words, Grammar grammar, AnswerGrammar answers,
                       const RecognizerConfig& config)
    : words_(std::move(words)),
      grammar_(std::move(grammar)),
      answers_(std::move(answers)),
      rejection_(config.rejection),
      candidate_thresholds_(config.candidates),
      min_answer_ms_(config.min_answer_ms) {}

void Recognizer::listen_for(Listening what) {
  pending_ = what;
  if (!in_utterance_) apply_listening();
}

// Outside an utterance of speech (the decoder itself is always in one).
void Recognizer::apply_listening() {
  if (pending_ == active_) return;
  words_->end_utterance();
  switch_search();
  words_->start_utterance();
}

// Between the decoder's utterances. A failure leaves the search as it was; the next utterance
// tries again.
void Recognizer::switch_search() {
  if (pending_ != active_ && words_->use_search(pending_ == Listening::answer)) active_ = pending_;
}

Recognizer::~Recognizer() = default;

std::size_t Recognizer::feed(std::span<const std::int16_t> samples, std::int64_t first_sample_ns,
                             std::vector<RecognitionResult>& out) {
  const std::int64_t cpu0 = thread_cpu_ns();
  const std::size_t before = out.size();
  for (std::size_t at = 0; at < samples.size(); at += kChunkSamples) {
    const auto chunk = samples.subspan(at, std::min(kChunkSamples, samples.size() - at));
    words_->process(chunk);
    next_sample_ns_ = first_sample_ns + std::int64_t(at + chunk.size()) * kNsPerSample;
    const bool speech = words_->in_speech();
    if (speech && !in_utterance_) {
      in_utterance_ = true;
      speech_start_ns_ = next_sample_ns_;
    } else if (!speech && in_utterance_) {
      out.push_back(end_utterance());
    }
  }
  cpu_ns_ += thread_cpu_ns() - cpu0;
  return out.size() - before;
}

std::optional<RecognitionResult> Recognizer::finish() {
  if (!in_utterance_) return std::nullopt;
  const std::int64_t cpu0 = thread_cpu_ns();
  RecognitionResult r = end_utterance();
  cpu_ns_ += thread_cpu_ns() - cpu0;
  return r;
}

void Recognizer::reset() {
  words_->end_utterance();
  switch_search();
  words_->start_utterance();
  in_utterance_ = false;
}

namespace {

// The spoken words (silence and fillers dropped) and the time they and the garbage took.
UtteranceEvidence evidence(const Grammar& g, const std::vector<ScoredSegment>& segs, std::vector<std::string>& words) {
  std::vector<const ScoredSegment*> spoken;
  for (const ScoredSegment& s : segs) {
    if (s.word.empty()) continue;
    words.push_back(s.word);
    spoken.push_back(&s);
  }
  UtteranceEvidence e;
  e.match = match_destination(g.phrases, words);
  for (const ScoredSegment* s : spoken)
    if (std::binary_search(g.garbage_words.begin(), g.garbage_words.end(), s->word))
      e.garbage_ms += (s->last_frame - s->first_frame + 1) * kMsPerFrame;
  if (!spoken.empty()) e.speech_ms = (spoken.back()->last_frame - spoken.front()->first_frame + 1) * kMsPerFrame;
  if (e.match.word_count > 0) {
    const ScoredSegment* first = spoken[e.match.first_word];
    const ScoredSegment* last = spoken[e.match.first_word + e.match.word_count - 1];
    e.destination_ms = (last->last_frame - first->first_frame + 1) * kMsPerFrame;
  }
  return e;
}

}  // namespace

// A request, or an answer naming a destination ("no, the library"): verdict and candidates.
// An answer without one: yes / no / a number, rejected like a request (garbage share, length).
void Recognizer::decide(const std::vector<std::string>& words, const UtteranceEvidence& e, RecognitionResult& r) const {
  if (r.heard_as == Listening::answer) {
    const AnswerMatch a = match_answer(answers_.phrases, words);
    if (a.kind != AnswerKind::none && e.match.destination < 0) {
      const bool garbage = float(e.garbage_ms) > rejection_.max_garbage_share * float(e.speech_ms);
      r.verdict = e.speech_ms < min_answer_ms_ ? Verdict::too_short
                  : garbage                    ? Verdict::mostly_garbage
                                               : Verdict::accepted;
      if (r.verdict == Verdict::accepted) {
        r.answer = a.kind;
        r.pick = a.pick;
        r.confidence = confidence(e, rejection_, r.verdict);
      }
      return;
    }
    if (a.kind == AnswerKind::no) r.answer = AnswerKind::no;  // "no, the library"
  }
  r.verdict = judge(e, rejection_);
  r.destination = r.verdict == Verdict::accepted ? e.match.destination : -1;
  r.confidence = confidence(e, rejection_, r.verdict);
  // Phones alone propose a destination only to a visitor who is asking for one; an answer's
  // garbage ("ph_dh ph_uh ph_l" for a "no") must not put names on the screen.
  if (r.heard_as == Listening::answer && r.verdict != Verdict::accepted) return;
  r.candidates = rank_candidates(grammar_, words, r.verdict, r.destination, r.confidence, candidate_thresholds_);
}

RecognitionResult Recognizer::end_utterance() {
  const std::int64_t t0 = wall_ns();
  words_->end_utterance();
  RecognitionResult r;
  r.text = words_->hypothesis();
  r.heard_as = active_;
  std::vector<std::string> words;
  const UtteranceEvidence e = evidence(grammar_, words_->segments(), words);
  decide(words, e, r);
  r.speech_ms = e.speech_ms;
  r.garbage_ms = e.garbage_ms;
  r.speech_start_ns = speech_start_ns_;
  r.decided_ns = next_sample_ns_;
  r.playback_share = playback_.share(speech_start_ns_, next_sample_ns_);
  in_utterance_ = false;
  switch_search();
  words_->start_utterance();
  r.final_decode_ns = wall_ns() - t0;
  return r;
}

}  // namespace kiosk::speech
