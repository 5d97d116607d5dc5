// Fuzzes the WAV reader (the sim microphone's clips, listen's input): any bytes give a WavData
// or an Error, never a crash; what reads has whole frames of samples.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "core/wav.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto wav = kiosk::parse_wav(std::span(reinterpret_cast<const std::byte*>(data), size), "fuzz.wav");
  if (!wav) return 0;
  if (wav->channels <= 0 || wav->samples.size() % static_cast<std::size_t>(wav->channels) != 0) std::abort();
  return 0;
}
