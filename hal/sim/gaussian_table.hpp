// Standard normal values from 64-bit random words, cheap enough for every depth pixel and
// microphone sample: a fixed table of 4096 quantiles of N(0, 1) indexed by the word's top
// bits (deterministic on every platform, no std:: distributions).
#pragma once

#include <cstdint>

namespace kiosk::hal::sim {

float standard_normal(std::uint64_t random_word);

}  // namespace kiosk::hal::sim
