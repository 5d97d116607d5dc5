#include "speech/candidates.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "speech/grammar_words.hpp"
#include "speech/speech_text.hpp"

namespace kiosk::speech {

namespace {

bool vowel(const std::string& p) {
  return !p.empty() && (p[0] == 'A' || p[0] == 'E' || p[0] == 'I' || p[0] == 'O' || p[0] == 'U');
}

float substitution(const std::string& a, const std::string& b) {
  if (a == b) return 0.0f;
  if (vowel(a) && vowel(b)) return 0.5f;
  if (!vowel(a) && !vowel(b)) return 0.75f;
  return 1.0f;
}

// "ph_aa" -> "AA"; anything else -> "".
std::string loop_phone(const std::string& word) {
  if (word.rfind("ph_", 0) != 0) return {};
  std::string p = word.substr(3);
  for (char& c : p) c = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  return p;
}

}  // namespace

float phone_similarity(std::span<const std::string> heard, std::span<const std::string> name) {
  const std::size_t n = heard.size(), m = name.size();
  if (n == 0 || m == 0) return 0.0f;
  std::vector<float> prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = float(j);
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = float(i);
    for (std::size_t j = 1; j <= m; ++j)
      cur[j] = std::min({prev[j] + 1.0f, cur[j - 1] + 1.0f, prev[j - 1] + substitution(heard[i - 1], name[j - 1])});
    std::swap(prev, cur);
  }
  return std::max(0.0f, 1.0f - prev[m] / float(std::max(n, m)));
}

std::vector<std::string> slot_phones(const Grammar& g, std::span<const std::string> words) {
  std::set<std::string> suffix_words;
  for (std::string_view s : carrier_suffixes())
    for (const std::string& w : split_on_spaces(s)) suffix_words.insert(w);
  std::set<std::string> destination_words;
  for (const DestinationPhrase& p : g.phrases) destination_words.insert(p.words.begin(), p.words.end());
  std::size_t end = words.size();
  while (end > 0 && suffix_words.count(words[end - 1]) && !destination_words.count(words[end - 1])) --end;
  std::size_t begin = end;
  while (begin > 0 && (destination_words.count(words[begin - 1]) || !loop_phone(words[begin - 1]).empty())) --begin;
  std::vector<std::string> out;
  for (std::size_t i = begin; i < end; ++i) {
    if (std::string p = loop_phone(words[i]); !p.empty()) {
      out.push_back(std::move(p));
      continue;
    }
    // The longest phrase that starts here (phrases come longest first); its phones, then past it.
    for (const DestinationPhrase& p : g.phrases) {
      if (i + p.words.size() > end || !std::equal(p.words.begin(), p.words.end(), words.begin() + std::ptrdiff_t(i)))
        continue;
      out.insert(out.end(), p.phones.begin(), p.phones.end());
      i += p.words.size() - 1;
      break;
    }
  }
  return out;
}

Candidates rank_candidates(const Grammar& g, std::span<const std::string> words, Verdict verdict, std::int32_t accepted,
                           float confidence, const CandidateThresholds& t) {
  Candidates c;
  const bool is_accepted = verdict == Verdict::accepted && accepted >= 0;
  if (is_accepted && confidence >= t.clear_confidence) {
    c.items[0] = {accepted, confidence};
    c.count = 1;
    c.doubt = 1.0f - confidence;
    return c;
  }
  // The best similarity of each destination over its phrases.
  const std::vector<std::string> heard = slot_phones(g, words);
  std::map<std::int32_t, float> best;
  for (const DestinationPhrase& p : g.phrases) {
    if (heard.size() < t.min_slot_phones) break;
    const float s = phone_similarity(heard, p.phones);
    auto [it, fresh] = best.emplace(p.destination, s);
    if (!fresh) it->second = std::max(it->second, s);
  }
  std::vector<Candidate> ranked;
  for (const auto& [d, s] : best)
    if (d != accepted) ranked.push_back({d, s});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  if (is_accepted) c.items[c.count++] = {accepted, std::max(confidence, best.count(accepted) ? best[accepted] : 0.0f)};
  const float top = ranked.empty() ? 0.0f : ranked.front().score;
  for (const Candidate& r : ranked) {
    if (c.count == kMaxCandidates || r.score < t.min_similarity || r.score < top - t.margin) break;
    c.items[c.count++] = r;
  }
  if (c.count >= 2) c.doubt = 1.0f - std::max(0.0f, c.items[0].score - c.items[1].score);
  else if (c.count == 1) c.doubt = 1.0f - c.items[0].score;
  return c;
}

}  // namespace kiosk::speech
