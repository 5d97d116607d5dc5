// listen: what the box would select from a recording.
//   listen --map MAP.blob FILE.wav [--json [OUT]]   destination, text, confidence, rtf
//   listen --map MAP.blob --device PCM [--channels N] [--seconds S] [--json]
//                                              live from an ALSA microphone, a line per utterance
//   listen --map MAP.blob --phrases            the destination phrases of the grammar ("id<TAB>words")
//   listen --map MAP.blob --grammar            the generated JSGF text and the build warnings
// FILE.wav: 16 kHz PCM, mono or multichannel (mixed down like the box's microphone array).
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/number_text.hpp"
#include "live.hpp"
#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "map/map_view.hpp"
#include "recording.hpp"
#include "speech/destination_speech.hpp"
#include "speech/speech_text.hpp"

namespace {

using namespace kiosk::speech;

struct Args {
  std::string map, wav;
  std::optional<std::string> json;  // --json [OUT]: "" is stdout
  bool phrases = false, grammar = false;
  kiosk::listen::LiveOptions live;  // live.device set: listen to a microphone
};

// Options are parsed strictly (runtime/core/number_text.hpp).
void declare(kiosk::cli::Parser& cli, Args& a) {
  cli.option("--map", a.map, "MAP.blob", "the map whose destinations are listened for").required();
  cli.positional("FILE.wav", a.wav, "16 kHz PCM, mono or multichannel (mixed down like the box's array)").optional();
  cli.optional_value("--json", a.json, "OUT", "as JSON, to OUT or stdout (live: one object a line, stdout)");
  cli.option("--device", a.live.device, "PCM", "listen live to an ALSA microphone (\"default\", \"hw:...\")");
  cli.option("--channels", a.live.channels, "N", "live: the microphone's channels", 0, 8);
  cli.option("--seconds", a.live.seconds, "S", "live: stop after S seconds", 0.0, 1e6);
  cli.flag("--phrases", a.phrases, "print the destination phrases of the grammar (\"id<TAB>words\")");
  cli.flag("--grammar", a.grammar, "print the generated JSGF text and the build warnings");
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

std::string selection_json(const Selection& s, const std::vector<DestinationSpeech>& dests) {
  const RecognitionResult* r = s.reported();
  const std::int32_t d = s.destination();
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
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

void print_selection(const Selection& s, const std::vector<DestinationSpeech>& dests) {
  const RecognitionResult* r = s.reported();
  const std::int32_t d = s.destination();
  std::printf("%s  (heard \"%s\", confidence %.3f, %s; RTF %.4f)\n",
              d < 0 ? "rejected" : dests[std::size_t(d)].id.c_str(), r ? r->text.c_str() : "",
              r ? double(r->confidence) : 0.0, r ? std::string(verdict_name(r->verdict)).c_str() : "silence", s.rtf());
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  kiosk::cli::Parser cli("listen", "what the box would select from a recording (or live from a microphone)");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const int modes = int(!a.wav.empty()) + int(!a.live.device.empty()) + int(a.phrases || a.grammar);
  if (modes != 1) return cli.usage_error("give one of FILE.wav, --device PCM, --phrases or --grammar");
  if (a.json && !a.live.device.empty() && !kiosk::cli::is_stdout(*a.json))
    return cli.usage_error("live, --json writes one object a line to stdout: give it no file");
  a.live.json = a.json.has_value();
  if (a.json)
    if (kiosk::Status s = kiosk::cli::check_output(*a.json); !s) return cli.fail(s.error().message);
  auto map = kiosk::map::MapFile::open(a.map);
  if (!map) return cli.fail(map.error().message);
  const std::vector<DestinationSpeech> dests = destination_speech(map->view());
  auto recognizer = Recognizer::create(RecognizerConfig{}, dests);
  if (!recognizer) return cli.fail(recognizer.error().message);
  if (a.phrases || a.grammar) return print_grammar(**recognizer, dests, a.phrases), 0;
  if (!a.live.device.empty()) return kiosk::listen::listen_live(**recognizer, dests, a.live);
  auto samples = load_mono_16k(a.wav);
  if (!samples) return cli.fail(samples.error().message);
  const Selection selection = run_recording(**recognizer, *samples);
  if (!a.json) return print_selection(selection, dests), 0;
  if (kiosk::Status s = kiosk::cli::write_output(*a.json, selection_json(selection, dests)); !s)
    return cli.fail(s.error().message);
  return 0;
}
