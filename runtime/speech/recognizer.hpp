// Recognizer: pocketsphinx with the map's grammar, fed 16 kHz mono in chunks. Utterances are
// cut by pocketsphinx's voice-activity detector (ps_get_in_speech, asked every 10 ms, with a
// hangover of vad_hangover_ms after the last speech frame); each one gives a RecognitionResult with the
// destination it selects, or -1 when it was rejected (rejection.hpp: the grammar's garbage
// path won, or the speech was too short). Not thread-safe: one thread feeds it (SpeechWorker's).
// Allocates while decoding; keep it off the tick thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "speech/answer.hpp"
#include "speech/candidates.hpp"
#include "speech/playback_activity.hpp"
#include "speech/grammar.hpp"
#include "speech/rejection.hpp"
#include "speech/sphinx_decoder.hpp"

namespace kiosk::speech {

struct RecognizerConfig {
  std::string model_dir = "/usr/share/pocketsphinx/model/en-us/en-us";
  std::string dictionary_path = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
  GrammarOptions grammar;
  RejectionThresholds rejection;
  CandidateThresholds candidates;
  // An answer ("no", "two") is short: the shortest speech taken as one.
  std::int32_t min_answer_ms = 150;
  // Silence after speech that ends an utterance. 230, not 250: the worst end-of-speech ->
  // destination latency on tune fell from 313 to 291 ms for 0.4 % of accuracy (README).
  std::int32_t vad_hangover_ms = 230;
  float vad_threshold = 2.0f;  // pocketsphinx -vad_threshold (log energy above the noise floor)
  // Further pocketsphinx options as "-name", "value" pairs (tuning runs: -beam, -lw, ...).
  std::vector<std::string> decoder_options;
};

// What the recognizer listens for: a request naming a destination, or an answer to what the
// screen shows (yes / no / a candidate's number, or a destination again: answer.hpp).
enum class Listening : std::uint8_t { request, answer };

struct RecognitionResult {
  std::int32_t destination = -1;  // the grammar's accepted destination (map.destinations()), -1: none
  // The destinations it may have been, ranked (candidates.hpp); act on none of them before
  // the visitor confirms. Empty: ask again.
  Candidates candidates;
  Listening heard_as = Listening::request;
  AnswerKind answer = AnswerKind::none;  // an answer heard (Listening::answer only)
  std::int32_t pick = -1;                // AnswerKind::pick: the candidate's 0-based number
  Verdict verdict = Verdict::garbage;
  std::string text;         // the decoder's words ("take me to the library")
  float confidence = 0.0f;  // 0..1, 0 when rejected (rejection.hpp: confidence())
  std::int32_t speech_ms = 0;
  std::int32_t garbage_ms = 0;  // time in garbage-loop words
  // Share of the utterance during which the guide's own voice was playing (note_playback;
  // 0 when nothing was noted): an answer heard over it may be the guide's echo.
  float playback_share = 0.0f;
  std::int64_t speech_start_ns = 0;  // stream time: when the detector heard speech start
  std::int64_t decided_ns = 0;       // stream time of the sample that closed the utterance
  std::int64_t final_decode_ns = 0;  // wall time of ending the utterance and reading the lattice
};

class Recognizer {
 public:
  // Loads the model and dictionary and sets the grammar built from `destinations`. Errors name
  // the model path or the grammar problem.
  static Result<std::unique_ptr<Recognizer>> create(const RecognizerConfig& config,
                                                    std::span<const DestinationSpeech> destinations);
  ~Recognizer();
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  // Feeds samples whose first one was captured at stream time first_sample_ns; every
  // utterance that ended inside them is appended to `out`. Returns how many were appended.
  std::size_t feed(std::span<const std::int16_t> samples, std::int64_t first_sample_ns,
                   std::vector<RecognitionResult>& out);
  // What the speaker played (the echo canceller's reference), on feed()'s stream clock; call
  // it for the same samples before or after feeding the microphone's.
  void note_playback(std::span<const std::int16_t> reference, std::int64_t first_sample_ns) {
    playback_.note(reference, first_sample_ns);
  }
  // Ends an utterance in progress now (listening window closed, end of a file).
  std::optional<RecognitionResult> finish();
  // Drops an utterance in progress without a result.
  void reset();
  // Requests or answers from the next utterance on (one in progress is decoded as it began).
  void listen_for(Listening what);
  Listening listening_for() const { return pending_; }

  bool in_speech() const { return in_utterance_; }
  // CPU time this thread spent in feed() and finish() so far (for the real-time factor).
  double cpu_seconds() const { return double(cpu_ns_) * 1e-9; }
  const Grammar& grammar() const { return grammar_; }

 private:
  Recognizer(std::unique_ptr<SphinxDecoder> words, Grammar grammar, AnswerGrammar answers,
             const RecognizerConfig& config);
  RecognitionResult end_utterance();
  void decide(const std::vector<std::string>& words, const UtteranceEvidence& e, RecognitionResult& r) const;
  void apply_listening();
  void switch_search();

  std::unique_ptr<SphinxDecoder> words_;
  Grammar grammar_;
  AnswerGrammar answers_;
  RejectionThresholds rejection_;
  CandidateThresholds candidate_thresholds_;
  std::int32_t min_answer_ms_ = 150;
  Listening active_ = Listening::request, pending_ = Listening::request;
  bool in_utterance_ = false;
  std::int64_t speech_start_ns_ = 0;
  std::int64_t next_sample_ns_ = 0;
  std::int64_t cpu_ns_ = 0;
  PlaybackActivity playback_;
};

}  // namespace kiosk::speech
