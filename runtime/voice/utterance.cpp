#include "voice/utterance.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::voice {

float mouth_openness(const Utterance& u, double t_s) {
  if (u.mouth.empty() || !(t_s >= 0) || t_s > u.duration_s()) return 0.0f;
  const double k = t_s / kMouthStep_s;
  const auto i = static_cast<std::size_t>(k);
  if (i + 1 >= u.mouth.size()) return u.mouth.back().openness;
  const float f = static_cast<float>(k - static_cast<double>(i));
  return u.mouth[i].openness + f * (u.mouth[i + 1].openness - u.mouth[i].openness);
}

int word_at(const Utterance& u, double t_s) {
  const auto after = std::upper_bound(u.words.begin(), u.words.end(), t_s,
                                      [](double t, const WordTiming& w) { return t < w.start_s; });
  return static_cast<int>(after - u.words.begin()) - 1;
}

std::string_view spoken_prefix(const Utterance& u, double t_s) {
  const int w = word_at(u, t_s);
  if (w < 0) return {};
  const std::string_view text = u.text;
  if (w + 1 >= static_cast<int>(u.words.size())) return text;
  const std::size_t next = u.words[w + 1].text_offset_bytes;
  // Up to the next word, without the spaces before it.
  std::size_t end = std::min<std::size_t>(next, text.size());
  while (end > 0 && text[end - 1] == ' ') --end;
  const WordTiming& word = u.words[w];
  const std::size_t word_end = std::size_t{word.text_offset_bytes} + word.text_length_bytes;
  return text.substr(0, std::min(text.size(), std::max(end, word_end)));
}

}  // namespace kiosk::voice
