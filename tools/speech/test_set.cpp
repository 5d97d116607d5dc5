#include "test_set.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/run_program.hpp"

namespace kiosk::speech {

namespace {

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, '\t')) out.push_back(field);
  return out;
}

Result<TestItem> parse_item(const std::vector<std::string>& f, const std::filesystem::path& folder) {
  if (f.size() != 8) return make_error("expected 8 tab-separated fields, found " + std::to_string(f.size()));
  TestItem t;
  t.path = (folder / f[0]).string();
  t.expected = f[1];
  t.split = f[2];
  t.voice = f[3];
  t.noise = f[5];
  t.text = f[7];
  try {
    t.speed_wpm = std::stoi(f[4]);
    t.speech_end_s = std::stod(f[6]);
  } catch (const std::exception&) {
    return make_error("speed_wpm or speech_end_s is not a number");
  }
  return t;
}

std::int32_t index_of(std::span<const DestinationSpeech> destinations, const std::string& id) {
  for (std::size_t i = 0; i < destinations.size(); ++i)
    if (destinations[i].id == id) return std::int32_t(i);
  return -1;
}

}  // namespace

Result<std::string> ensure_test_set(const std::string& script, const std::string& listen, const std::string& map,
                                    const std::string& folder, bool reduced) {
  namespace fs = std::filesystem;
  const std::string manifest = folder + "/manifest.tsv";
  std::error_code ec;
  if (fs::exists(manifest, ec) && fs::last_write_time(manifest, ec) >= fs::last_write_time(script, ec) && !ec)
    return manifest;
  fs::remove_all(folder, ec);
  std::vector<std::string> argv = {script, "--listen", listen, "--map", map, "--out", folder};
  if (reduced) argv.emplace_back("--reduced");
  if (Status s = run_program(argv); !s) return s.error();  // no shell: any path is one argument
  return manifest;
}

Result<std::vector<TestItem>> read_manifest(const std::string& path, const std::string& split) {
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot open (run tools/speech/make_test_set.sh)");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<TestItem> items;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    auto item = parse_item(split_tabs(line), folder);
    if (!item) return make_error(path + ": line " + std::to_string(number) + ": " + item.error().message);
    if (split.empty() || item->split == split) items.push_back(std::move(*item));
  }
  if (items.empty()) return make_error(path + ": no recordings" + (split.empty() ? "" : " in split " + split));
  return items;
}

double Outcome::latency_ms() const {
  const RecognitionResult* r = selection.reported();
  if (!r) return 0.0;
  return double(r->decided_ns) / 1e6 - item->speech_end_s * 1e3 + double(r->final_decode_ns) / 1e6;
}

double Score::latency_percentile_ms(double p) const {
  if (latency_ms.empty()) return 0.0;
  std::vector<double> v = latency_ms;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

Result<std::vector<Outcome>> run_items(Recognizer& recognizer, std::span<const DestinationSpeech> destinations,
                                       std::span<const TestItem> items) {
  std::vector<Outcome> out;
  for (const TestItem& item : items) {
    auto samples = load_mono_16k(item.path);
    if (!samples) return samples.error();
    const std::int32_t expected = item.in_grammar() ? index_of(destinations, item.expected) : -1;
    if (item.in_grammar() && expected < 0)
      return make_error(item.path + ": no destination '" + item.expected + "' in the map");
    out.push_back({&item, expected, run_recording(recognizer, *samples)});
  }
  return out;
}

Score score(std::span<const Outcome> outcomes) {
  Score s;
  for (const Outcome& o : outcomes) {
    s.audio_s += o.selection.audio_s;
    s.decode_s += o.selection.decode_s;
    const std::int32_t got = o.selection.destination();
    if (!o.item->in_grammar()) {
      ++s.oog_total;
      s.oog_rejected += got < 0;
      continue;
    }
    ++s.in_total;
    if (got == o.expected) {
      ++s.in_correct;
      s.latency_ms.push_back(o.latency_ms());
    } else {
      ++(got < 0 ? s.in_rejected : s.in_wrong);
    }
  }
  return s;
}

}  // namespace kiosk::speech
