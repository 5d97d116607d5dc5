#include "speech/sphinx_decoder.hpp"

#include <pocketsphinx.h>
#include <sphinxbase/ckd_alloc.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "speech/recognizer.hpp"

namespace kiosk::speech {

namespace {

constexpr std::int32_t kMsPerFrame = 10;

std::string grammar_word(const char* w) {
  if (!w || w[0] == '<' || w[0] == '[' || w[0] == '(') return {};
  std::string s(w);
  if (auto p = s.find('('); p != std::string::npos) s.resize(p);
  return s;
}

// Our defaults, then config.decoder_options on top (sphinxbase refuses a name given twice).
std::map<std::string, std::string> decoder_options(const RecognizerConfig& c) {
  std::map<std::string, std::string> o = {
      {"-hmm", c.model_dir},
      {"-dict", c.dictionary_path},
      {"-logfn", "/dev/null"},
      {"-vad_postspeech", std::to_string(std::max(1, c.vad_hangover_ms / kMsPerFrame))},
      {"-vad_threshold", std::to_string(c.vad_threshold)},
      {"-bestpath", "no"},
      // Tuned on the tune split (README): 8 Gaussians a frame instead of 4 (+1.5 % right,
      // RTF +0.004); no spectral noise subtraction (it smeared espeak's short words: +2 % of
      // out-of-grammar rejected, accuracy the same). Re-check -remove_noise in a noisy hall.
      {"-topn", "8"},
      {"-remove_noise", "no"},
      // Frequency warping (the front end's VTLN warp, fixed): the filterbank reads the spectrum
      // compressed by 1/1.05, which moves higher-pitched voices' formants toward the model's
      // (tune: +3 right, the female voice +2, the male +1; held-out it only traded one right
      // request for one more phrase rejected: README). Not a per-speaker estimate.
      {"-warp_type", "inverse_linear"},
      {"-warp_params", "1.05"}};
  for (std::size_t i = 0; i + 1 < c.decoder_options.size(); i += 2) o[c.decoder_options[i]] = c.decoder_options[i + 1];
  return o;
}

}  // namespace

struct SphinxDecoder::Handles {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
  ~Handles() {
    if (ps) ps_free(ps);
    if (config) cmd_ln_free_r(config);
  }
};

Result<std::unique_ptr<SphinxDecoder>> SphinxDecoder::create(const RecognizerConfig& c) {
  namespace fs = std::filesystem;
  if (!fs::exists(fs::path(c.model_dir) / "mdef"))
    return make_error(c.model_dir + ": not an acoustic model folder (no mdef; package pocketsphinx-en-us)");
  if (!fs::exists(c.dictionary_path)) return make_error(c.dictionary_path + ": no such dictionary");
  std::unique_ptr<SphinxDecoder> d(new SphinxDecoder);
  d->h_ = std::make_unique<Handles>();
  auto options = decoder_options(c);
  std::vector<const char*> argv;
  for (const auto& [name, value] : options) argv.insert(argv.end(), {name.c_str(), value.c_str()});
  d->h_->config = cmd_ln_parse_r(nullptr, ps_args(), int(argv.size()), const_cast<char**>(argv.data()), TRUE);
  if (!d->h_->config) return make_error(c.model_dir + ": pocketsphinx refused the configuration");
  d->h_->ps = ps_init(d->h_->config);
  if (!d->h_->ps) return make_error(c.model_dir + ": pocketsphinx could not load the model or " + c.dictionary_path);
  return d;
}

SphinxDecoder::~SphinxDecoder() = default;

std::optional<std::string> SphinxDecoder::lookup(const std::string& word) const {
  char* p = ps_lookup_word(h_->ps, word.c_str());
  if (!p) return std::nullopt;
  std::string s(p);
  ckd_free(p);
  return s;
}

Status SphinxDecoder::load_grammar(const Grammar& g, const std::string& answer_jsgf) {
  for (std::size_t i = 0; i < g.added_words.size(); ++i) {
    const AddedWord& w = g.added_words[i];
    if (ps_add_word(h_->ps, w.word.c_str(), w.phones.c_str(), i + 1 == g.added_words.size()) < 0)
      return make_error("grammar: the dictionary refused word '" + w.word + "' (" + w.phones + ")");
  }
  if (ps_set_jsgf_string(h_->ps, "kiosk", g.jsgf.c_str()) < 0 || ps_set_search(h_->ps, "kiosk") < 0)
    return make_error("grammar: pocketsphinx refused the generated JSGF");
  if (!answer_jsgf.empty() && ps_set_jsgf_string(h_->ps, "answer", answer_jsgf.c_str()) < 0)
    return make_error("answer grammar: pocketsphinx refused the generated JSGF");
  if (ps_start_utt(h_->ps) < 0) return make_error("pocketsphinx: could not start an utterance");
  return {};
}

Status SphinxDecoder::use_search(bool answer) {
  if (ps_set_search(h_->ps, answer ? "answer" : "kiosk") < 0)
    return make_error(std::string("pocketsphinx: no ") + (answer ? "answer" : "request") + " search");
  return {};
}

void SphinxDecoder::process(std::span<const std::int16_t> samples) {
  ps_process_raw(h_->ps, samples.data(), samples.size(), FALSE, FALSE);
}

bool SphinxDecoder::in_speech() const { return ps_get_in_speech(h_->ps) != 0; }
void SphinxDecoder::end_utterance() { ps_end_utt(h_->ps); }
void SphinxDecoder::start_utterance() { ps_start_utt(h_->ps); }

std::string SphinxDecoder::hypothesis() const {
  int32 score = 0;
  const char* hyp = ps_get_hyp(h_->ps, &score);
  return hyp ? hyp : "";
}

std::vector<ScoredSegment> SphinxDecoder::segments() const {
  std::vector<ScoredSegment> out;
  for (ps_seg_t* seg = ps_seg_iter(h_->ps); seg; seg = ps_seg_next(seg)) {
    ScoredSegment s{grammar_word(ps_seg_word(seg)), 0, 0};
    ps_seg_frames(seg, &s.first_frame, &s.last_frame);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace kiosk::speech
