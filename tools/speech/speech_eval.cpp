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

#include "cli/cli.hpp"
#include "core/file_io.hpp"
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

// A yes|no option into a bool of the config.
kiosk::cli::Take yes_no(std::string flag, bool& out) {
  return [flag, &out](const std::string& v) -> kiosk::Status {
    if (v != "yes" && v != "no") return kiosk::make_error(flag + ": '" + v + "' is not yes or no");
    out = v == "yes";
    return {};
  };
}

// Strict numbers (runtime/core/number_text.hpp) with their ranges.
void declare(kiosk::cli::Parser& cli, Args& a) {
  RecognizerConfig& c = a.config;
  cli.option("--map", a.map, "MAP.blob", "the map whose destinations are listened for").required();
  cli.option("--manifest", a.manifest, "manifest.tsv", "the test set (make_test_set.sh)").required();
  cli.option("--split", a.split, "tune|held", "only this split (default: all)");
  cli.option("--every", a.every, "N", "use every N-th recording (quick tuning runs)", std::size_t{1},
             std::size_t{1000000});
  cli.option("--tsv", a.tsv, "OUT", "one line per recording, for tuning");
  cli.option("--garbage", "none|words|phones|both", "the garbage model", [&c](const std::string& v) {
    return parse_garbage(v, c.grammar.garbage)
               ? kiosk::Status{}
               : kiosk::make_error("--garbage: '" + v + "' is not none, words, phones or both");
  });
  cli.option("--garbage-weight", c.grammar.garbage_weight, "W", "garbage path weight", 0.0, 1.0);
  cli.option("--min-speech-ms", c.rejection.min_speech_ms, "N", "rejection: shortest speech", 0, 60000);
  cli.option("--min-destination-ms", c.rejection.min_destination_ms, "N", "rejection: shortest destination", 0, 60000);
  cli.option("--max-garbage-share", c.rejection.max_garbage_share, "F", "rejection: most garbage", 0.0f, 1.0f);
  cli.option("--slot-garbage", "yes|no", "garbage inside the destination slot",
             yes_no("--slot-garbage", c.grammar.garbage_in_destination_slot));
  cli.option("--vowel-variants", "yes|no", "long/short vowel variants",
             yes_no("--vowel-variants", c.grammar.vowel_variants));
  cli.option("--openers", "yes|no", "opening phrases (\"where is\")", yes_no("--openers", c.grammar.openers));
  cli.option("--hangover-ms", c.vad_hangover_ms, "N", "voice activity hangover", 0, 60000);
  cli.repeated("--ps", "-NAME=VALUE", "any pocketsphinx option, e.g. --ps -topn=8",
               [&c](const std::string& v) -> kiosk::Status {
                 const auto eq = v.find('=');
                 if (eq == std::string::npos) return kiosk::make_error("--ps: '" + v + "' is not -NAME=VALUE");
                 c.decoder_options.insert(c.decoder_options.end(), {v.substr(0, eq), v.substr(eq + 1)});
                 return {};
               });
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
  kiosk::cli::Parser cli("speech_eval", "scores the recognizer on the synthetic test set");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (!a.tsv.empty())
    if (kiosk::Status s = kiosk::check_output_path(a.tsv); !s) return cli.fail(s.error().message);
  auto map = kiosk::map::MapFile::open(a.map);
  if (!map) return cli.fail(map.error().message);
  const std::vector<DestinationSpeech> dests = destination_speech(map->view());
  auto items = read_manifest(a.manifest, a.split);
  if (!items) return cli.fail(items.error().message);
  std::vector<TestItem> picked;
  for (std::size_t i = 0; i < items->size(); i += a.every) picked.push_back((*items)[i]);
  *items = std::move(picked);
  auto recognizer = Recognizer::create(a.config, dests);
  if (!recognizer) return cli.fail(recognizer.error().message);
  auto outcomes = run_items(**recognizer, dests, *items);
  if (!outcomes) return cli.fail(outcomes.error().message);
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
