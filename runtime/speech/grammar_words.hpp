// The fixed vocabulary of the grammar around the destination names: openers ("excuse me"),
// carrier phrases before and after a destination ("take me to the ...", "..., please"), the filler words of the garbage
// path (common English words, so that out-of-grammar speech has somewhere to go other than a
// destination), and the phones of the en-us acoustic model (the optional phone-loop garbage).
#pragma once

#include <span>
#include <string_view>

namespace kiosk::speech {

// Said before a destination, each optionally followed by "the" ("where is [the]").
std::span<const std::string_view> carrier_prefixes();
// Said before the whole request to open it politely ("excuse me, where is the library").
std::span<const std::string_view> request_openers();
// Said after a destination ("the gym, please").
std::span<const std::string_view> carrier_suffixes();
// Common English words for the garbage loop. Words that name a destination are left out of
// the loop when the grammar is built.
std::span<const std::string_view> filler_words();
// The 39 phones of the CMU en-us model (ARPAbet, as in cmudict).
std::span<const std::string_view> model_phones();

}  // namespace kiosk::speech
