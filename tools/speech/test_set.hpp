// The synthetic speech test set (make_test_set.sh): its manifest and how the recognizer scores
// on it. manifest.tsv, one recording a line, tab-separated:
//   file  expected  split  voice  speed_wpm  noise  speech_end_s  text
// expected is a destination id, or "-" for an out-of-grammar phrase; split is "tune", "held" or
// "opener";
// speech_end_s is where the speech ends in the file (the generator trims and pads it).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "recording.hpp"
#include "speech/grammar.hpp"

namespace kiosk::speech {

struct TestItem {
  std::string path;      // absolute (manifest folder + file)
  std::string expected;  // destination id or "-"
  std::string split;
  std::string voice;
  int speed_wpm = 0;
  std::string noise;
  double speech_end_s = 0.0;
  std::string text;
  bool in_grammar() const { return expected != "-"; }
};

// The manifest of the test set in `folder`, made by `script` (make_test_set.sh --listen LISTEN --map MAP
// --out FOLDER [--reduced]) when the folder has none or has one older than the script: a set made by an
// earlier script would lack what the script makes now. Errors name the command that failed.
Result<std::string> ensure_test_set(const std::string& script, const std::string& listen, const std::string& map,
                                    const std::string& folder, bool reduced);

// Items of `split` ("" for all). Errors name the manifest and the line.
Result<std::vector<TestItem>> read_manifest(const std::string& path, const std::string& split);

struct Outcome {
  const TestItem* item = nullptr;
  std::int32_t expected = -1;  // destination index, -1 out of grammar
  Selection selection;
  bool right() const { return selection.destination() == expected; }
  // End of speech -> destination selected: audio past the end plus the final decode (ms).
  double latency_ms() const;
};

struct Score {
  int in_total = 0, in_correct = 0, in_wrong = 0, in_rejected = 0;
  int oog_total = 0, oog_rejected = 0;
  double audio_s = 0.0, decode_s = 0.0;
  std::vector<double> latency_ms;  // of the correct in-grammar selections
  double accuracy() const { return in_total ? double(in_correct) / in_total : 0.0; }
  double rejection() const { return oog_total ? double(oog_rejected) / oog_total : 0.0; }
  double rtf() const { return audio_s > 0 ? decode_s / audio_s : 0.0; }
  double latency_percentile_ms(double p) const;
};

// Runs every item through the recognizer (one decoder, reused). Errors name the file.
Result<std::vector<Outcome>> run_items(Recognizer& recognizer, std::span<const DestinationSpeech> destinations,
                                       std::span<const TestItem> items);
Score score(std::span<const Outcome> outcomes);

}  // namespace kiosk::speech
