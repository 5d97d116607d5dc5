// A thin owner of one pocketsphinx decoder (ps_decoder_t + its configuration): created for a
// JSGF grammar, fed raw audio, and read back as segments. Only
// recognizer.cpp uses it; nothing of pocketsphinx leaks into the other headers.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "speech/grammar.hpp"

namespace kiosk::speech {

struct RecognizerConfig;

struct ScoredSegment {
  std::string word;     // as the grammar spells it ("the(2)" -> "the"); "" for silence/fillers
  int first_frame = 0;  // 10 ms frames; the count runs on across utterances
  int last_frame = 0;
};

class SphinxDecoder {
 public:
  static Result<std::unique_ptr<SphinxDecoder>> create(const RecognizerConfig& config);
  ~SphinxDecoder();
  SphinxDecoder(const SphinxDecoder&) = delete;
  SphinxDecoder& operator=(const SphinxDecoder&) = delete;

  std::optional<std::string> lookup(const std::string& word) const;
  // Adds the words, sets the request JSGF (and the answer JSGF as a second search when given),
  // starts an utterance on the request search.
  Status load_grammar(const Grammar& grammar, const std::string& answer_jsgf = {});
  // Between end_utterance() and start_utterance(): the request or the answer search for the
  // next utterance. pocketsphinx keeps the front end (its live CMN) across it.
  Status use_search(bool answer);

  void process(std::span<const std::int16_t> samples);
  bool in_speech() const;
  void end_utterance();
  void start_utterance();
  std::string hypothesis() const;
  std::vector<ScoredSegment> segments() const;

 private:
  SphinxDecoder() = default;
  struct Handles;
  std::unique_ptr<Handles> h_;
};

}  // namespace kiosk::speech
