// Text as the recogniser sees it: lowercase ASCII words, punctuation stripped. A hyphen or any
// other punctuation separates words ("Campus-mae Station" -> "campus mae station"); an
// apostrophe inside a word is dropped ("i'm" -> "im"). Text with non-ASCII characters (the
// Japanese names and aliases) has no English words and gives an empty list.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kiosk::speech {

std::vector<std::string> speech_words(std::string_view text);

// A decoder's hypothesis as it is ("ph_aa ph_b <sil>"): split on spaces only, nothing stripped.
std::vector<std::string> split_on_spaces(std::string_view text);

// Words joined by single spaces.
std::string join_words(const std::vector<std::string>& words);

}  // namespace kiosk::speech
