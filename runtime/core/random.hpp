// splitmix64 (Steele, Lea, Flood 2014): a tiny deterministic generator, the same sequence for a
// seed on every platform and standard library (std:: distributions are not portable).
#pragma once

#include <cstdint>

namespace kiosk {

inline std::uint64_t splitmix64_next(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace kiosk
