// listen --device: the recognizer on a live ALSA microphone, one line per utterance heard, for
// checking a kiosk's microphone and what it understands (the box's own path: hal::AlsaCapture,
// mixed down to 16 kHz mono, fed in the order and chunks it arrives).
#pragma once

#include <span>
#include <string>

#include "speech/destination_speech.hpp"
#include "speech/recognizer.hpp"

namespace kiosk::listen {

struct LiveOptions {
  std::string device;  // "default", "hw:CARD=Sensor", "null"
  int channels = 0;    // 0: as many as the device offers
  double seconds = 0;  // 0: until interrupted (SIGINT / SIGTERM)
  bool json = false;   // one JSON object a line instead of text
};

// Returns the exit code: 0, or 1 with the error on stderr (naming the device).
int listen_live(speech::Recognizer& recognizer, std::span<const speech::DestinationSpeech> destinations,
                const LiveOptions& options);

}  // namespace kiosk::listen
