// speech_eval: scores the recognizer on the synthetic test set and writes one line per
// recording (for tuning the rejection thresholds on the "tune" split).
//   speech_eval --map MAP.blob --manifest manifest.tsv [--split tune|held] [--every N] [--tsv OUT]
//               [--garbage none|words|phones|both] [--garbage-weight W]
//               [--min-speech-ms N] [--min-destination-ms N] [--max-garbage-share F] [--slot-garbage yes|no]
//               [--vowel-variants yes|no] [--openers yes|no] [--hangover-ms N]
//               [--ps -name=value]...   (any pocketsphinx option, e.g. --ps -topn=8)
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

#include "core/number_text.hpp"
#include "map/map_view.hpp"
#include "speech/destination_speech.hpp"
#include "test_set.hpp"

namespace {

using namespace kiosk::speech;

struct Args {
  std::string map, manifest, split, tsv;
  std::size_t every = 1;  // use every n-th recording (quick tuning runs)
  RecognizerConfig config;
};

bool parse_garbage(std::string_view v, GarbageKind& out) {
  if (v == "none") out = GarbageKind::none;
  else if (v == "words") out = GarbageKind::words;
  else if (v == "phones") out = GarbageKind::phones;
  else if (v == "both") out = GarbageKind::words_and_phones;
  else return false;
  return true;
}

// Strict numbers (runtime/core/number_text.hpp); a refused one is said on stderr.
bool numeric(std::string_view k, const std::string& v, Args& a) {
  kiosk::Status s;
  int whole = 0;
  double real = 0;
  auto ms = [&](std::int32_t& out) {
    if ((s = kiosk::parse_into(k, v, whole, 0, 60000))) out = whole;
  };
  if (k == "--every") {
    if ((s = kiosk::parse_into(k, v, whole, 1, 1000000))) a.every = static_cast<std::size_t>(whole);
  } else if (k == "--garbage-weight") {
    if ((s = kiosk::parse_into(k, v, real, 0.0, 1.0))) a.config.grammar.garbage_weight = real;
  } else if (k == "--max-garbage-share") {
    if ((s = kiosk::parse_into(k, v, real, 0.0, 1.0))) a.config.rejection.max_garbage_share = static_cast<float>(real);
  } else if (k == "--min-speech-ms") ms(a.config.rejection.min_speech_ms);
  else if (k == "--min-destination-ms") ms(a.config.rejection.min_destination_ms);
  else if (k == "--hangover-ms") ms(a.config.vad_hangover_ms);
  else return false;
  if (!s) std::fprintf(stderr, "speech_eval: %s\n", s.error().message.c_str());
  return s.ok();
}

bool is_numeric(std::string_view k) {
  return k == "--every" || k == "--garbage-weight" || k == "--max-garbage-share" || k == "--min-speech-ms" ||
         k == "--min-destination-ms" || k == "--hangover-ms";
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view k = argv[i];
    const std::string v = argv[i + 1];
    if (k == "--map") a.map = v;
    else if (k == "--manifest") a.manifest = v;
    else if (k == "--split") a.split = v;
    else if (k == "--tsv") a.tsv = v;
    else if (is_numeric(k)) {
      if (!numeric(k, v, a)) return false;
    } else if (k == "--garbage") {
      if (!parse_garbage(v, a.config.grammar.garbage)) return false;
    } else if (k == "--vowel-variants") a.config.grammar.vowel_variants = v == "yes";
    else if (k == "--openers") a.config.grammar.openers = v == "yes";
    else if (k == "--slot-garbage") a.config.grammar.garbage_in_destination_slot = v == "yes";
    else if (k == "--ps" && v.find('=') != std::string::npos)  // --ps -beam=1e-60
      a.config.decoder_options.insert(a.config.decoder_options.end(),
                                      {v.substr(0, v.find('=')), v.substr(v.find('=') + 1)});
    else return false;
  }
  return argc % 2 == 1 && !a.map.empty() && !a.manifest.empty();
}

void write_tsv(const std::string& path, std::span<const Outcome> outcomes, std::span<const DestinationSpeech> dests) {
  std::ofstream out(path);
  out << "file\texpected\tgot\tverdict\tgarbage_ms\tspeech_ms\tlatency_ms\tutterances\tconfidence\ttext\n";
  for (const Outcome& o : outcomes) {
    const RecognitionResult* r = o.selection.reported();
    const std::int32_t got = o.selection.destination();
    out << o.item->path << '\t' << o.item->expected << '\t' << (got < 0 ? "-" : dests[std::size_t(got)].id) << '\t'
        << (r ? verdict_name(r->verdict) : "silence") << '\t' << (r ? r->garbage_ms : 0) << '\t'
        << (r ? r->speech_ms : 0) << '\t' << o.latency_ms() << '\t' << o.selection.utterances.size() << '\t'
        << (r ? r->confidence : 0.0f) << '\t' << (r ? r->text : "") << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) return std::fputs("usage: see the header of tools/speech/speech_eval.cpp\n", stderr), 2;
  auto map = kiosk::map::MapFile::open(a.map);
  if (!map) return std::fprintf(stderr, "speech_eval: %s\n", map.error().message.c_str()), 1;
  const std::vector<DestinationSpeech> dests = destination_speech(map->view());
  auto items = read_manifest(a.manifest, a.split);
  if (!items) return std::fprintf(stderr, "speech_eval: %s\n", items.error().message.c_str()), 1;
  std::vector<TestItem> picked;
  for (std::size_t i = 0; i < items->size(); i += a.every) picked.push_back((*items)[i]);
  *items = std::move(picked);
  auto recognizer = Recognizer::create(a.config, dests);
  if (!recognizer) return std::fprintf(stderr, "speech_eval: %s\n", recognizer.error().message.c_str()), 1;
  auto outcomes = run_items(**recognizer, dests, *items);
  if (!outcomes) return std::fprintf(stderr, "speech_eval: %s\n", outcomes.error().message.c_str()), 1;
  if (!a.tsv.empty()) write_tsv(a.tsv, *outcomes, dests);
  const Score s = score(*outcomes);
  std::printf(
      "in-grammar %d: right %d (%.1f %%), wrong %d, rejected %d | out-of-grammar %d: rejected %d (%.1f %%) | "
      "RTF %.4f | latency p50 %.0f ms, p95 %.0f ms, max %.0f ms\n",
      s.in_total, s.in_correct, 100 * s.accuracy(), s.in_wrong, s.in_rejected, s.oog_total, s.oog_rejected,
      100 * s.rejection(), s.rtf(), s.latency_percentile_ms(0.5), s.latency_percentile_ms(0.95),
      s.latency_percentile_ms(1.0));
  return 0;
}
