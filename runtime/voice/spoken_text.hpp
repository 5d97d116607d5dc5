// What the voice is given to say for a shown sentence: the same text with the abbreviations a
// person reads out in full ("about 60 m" -> "about 60 metres", "1.5 km" -> "1.5 kilometres"; a
// bare "m" after a number is otherwise spelt "em" by espeak-ng), and for every byte of it the
// byte of the shown text it came from, so that word events map back onto the subtitle.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kiosk::voice {

struct SpokenText {
  std::string text;                               // what espeak-ng says
  std::vector<std::uint32_t> shown_offset_bytes;  // per byte of text, plus one for its end
};

// Overwrites `out` (its capacity is reused).
void make_spoken_text(std::string_view shown, SpokenText& out);

}  // namespace kiosk::voice
