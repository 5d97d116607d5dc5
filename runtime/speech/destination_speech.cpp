#include "speech/destination_speech.hpp"

namespace kiosk::speech {

std::vector<DestinationSpeech> destination_speech(const map::MapView& map) {
  std::vector<DestinationSpeech> out;
  for (const map::DestinationRecord& d : map.destinations()) {
    DestinationSpeech s;
    s.id = std::string(map.text(d.id));
    s.texts.push_back(std::string(map.text(d.name_en)));
    for (std::uint32_t i = 0; i < d.alias_count; ++i) s.texts.push_back(std::string(map.alias(d, i)));
    s.texts.push_back(s.id);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace kiosk::speech
