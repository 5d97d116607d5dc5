// listen: what the box would select from a recording.
//   listen --map MAP.blob FILE.wav [--json]    destination, text, confidence, rtf
//   listen --map MAP.blob --device PCM [--channels N] [--seconds S] [--json]
//                                              live from an ALSA microphone, a line per utterance
//   listen --map MAP.blob --phrases            the destination phrases of the grammar ("id<TAB>words")
//   listen --map MAP.blob --grammar            the generated JSGF text and the build warnings
// FILE.wav: 16 kHz PCM, mono or multichannel (mixed down like the box's microphone array).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/number_text.hpp"
#include "live.hpp"
#include "map/map_view.hpp"
#include "recording.hpp"
#include "speech/destination_speech.hpp"
#include "speech/speech_text.hpp"

namespace {

using namespace kiosk::speech;

constexpr const char* kUsage =
    "usage: listen --map MAP.blob FILE.wav [--json]\n"
    "       listen --map MAP.blob --device PCM [--channels N] [--seconds S] [--json]\n"
    "       listen --map MAP.blob --phrases | --grammar\n";

struct Args {
  std::string map, wav;
  bool json = false, phrases = false, grammar = false;
  kiosk::listen::LiveOptions live;  // live.device set: listen to a microphone
};

// Options are parsed strictly (runtime/core/number_text.hpp); a refusal is said on stderr.
bool parse(int argc, char** argv, Args& a) {
  auto strict = [](kiosk::Status s) {
    if (!s) std::fprintf(stderr, "listen: %s\n", s.error().message.c_str());
    return s.ok();
  };
  for (int i = 1; i < argc; ++i) {
    const std::string_view k = argv[i];
    if (k == "--map" && i + 1 < argc) a.map = argv[++i];
    else if (k == "--json") a.json = a.live.json = true;
    else if (k == "--device" && i + 1 < argc) a.live.device = argv[++i];
    else if (k == "--seconds" && i + 1 < argc) {
      if (!strict(kiosk::parse_into(k, argv[++i], a.live.seconds, 0.0, 1e6))) return false;
    } else if (k == "--channels" && i + 1 < argc) {
      if (!strict(kiosk::parse_into(k, argv[++i], a.live.channels, 0, 8))) return false;
    } else if (k == "--phrases") a.phrases = true;
    else if (k == "--grammar") a.grammar = true;
    else if (!k.starts_with("--") && a.wav.empty()) a.wav = std::string(k);
    else return false;
  }
  return !a.map.empty() && (a.phrases || a.grammar || !a.wav.empty() || !a.live.device.empty());
}

void print_grammar(const Recognizer& r, const std::vector<DestinationSpeech>& dests, bool phrases) {
  const Grammar& g = r.grammar();
  if (phrases) {
    for (const DestinationPhrase& p : g.phrases)
      std::printf("%s\t%s\n", dests[std::size_t(p.destination)].id.c_str(), join_words(p.words).c_str());
    return;
  }
  std::printf("%s", g.jsgf.c_str());
  for (const std::string& w : g.warnings) std::fprintf(stderr, "listen: %s\n", w.c_str());
}

void print_selection(const Selection& s, const std::vector<DestinationSpeech>& dests, bool json) {
  const RecognitionResult* r = s.reported();
  const std::int32_t d = s.destination();
  if (json) {
    nlohmann::ordered_json j;
    j["destination"] = d < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(dests[std::size_t(d)].id);
    j["text"] = r ? r->text : "";
    j["confidence"] = r ? r->confidence : 0.0f;
    j["rtf"] = s.rtf();
    j["verdict"] = r ? std::string(verdict_name(r->verdict)) : "silence";
    j["utterances"] = nlohmann::ordered_json::array();
    for (const RecognitionResult& u : s.utterances)
      j["utterances"].push_back({{"text", u.text},
                                 {"verdict", std::string(verdict_name(u.verdict))},
                                 {"speech_ms", u.speech_ms},
                                 {"garbage_ms", u.garbage_ms}});
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return;
  }
  std::printf("%s  (heard \"%s\", confidence %.3f, %s; RTF %.4f)\n",
              d < 0 ? "rejected" : dests[std::size_t(d)].id.c_str(), r ? r->text.c_str() : "",
              r ? double(r->confidence) : 0.0, r ? std::string(verdict_name(r->verdict)).c_str() : "silence", s.rtf());
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) return std::fputs(kUsage, stderr), 2;
  auto map = kiosk::map::MapFile::open(a.map);
  if (!map) return std::fprintf(stderr, "listen: %s\n", map.error().message.c_str()), 1;
  const std::vector<DestinationSpeech> dests = destination_speech(map->view());
  auto recognizer = Recognizer::create(RecognizerConfig{}, dests);
  if (!recognizer) return std::fprintf(stderr, "listen: %s\n", recognizer.error().message.c_str()), 1;
  if (a.phrases || a.grammar) return print_grammar(**recognizer, dests, a.phrases), 0;
  if (!a.live.device.empty()) return kiosk::listen::listen_live(**recognizer, dests, a.live);
  auto samples = load_mono_16k(a.wav);
  if (!samples) return std::fprintf(stderr, "listen: %s\n", samples.error().message.c_str()), 1;
  print_selection(run_recording(**recognizer, *samples), dests, a.json);
  return 0;
}
