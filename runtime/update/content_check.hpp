// Semantic validation of a content's blobs, with the runtime's own readers: what a signature
// cannot prove. A bundle whose hashes are right can still carry blobs a buggy compiler wrote
// (indices out of range, NaN costs, transitions pointing nowhere); MotionDatabase::open() and
// MapView::open() refuse those, and then every route the box can explain must plan from "you
// are here" and the two blobs must be made for the same board. Runs before any switch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/resident_window.hpp"
#include "core/result.hpp"

namespace kiosk::update {

struct ContentFacts {
  std::uint32_t motion_frames = 0;
  std::uint32_t motion_states = 0;
  std::uint32_t destinations = 0;
  std::uint32_t routes_planned = 0;
};

// Bounded residency while checking (core/resident_window.hpp): one window per mapped blob, or
// nullptr to keep the pages.
struct ContentWindows {
  ResidentWindow* motion = nullptr;
  ResidentWindow* map = nullptr;
};

// `motion` and `map` must be 8-byte aligned (a mapping, or a 64-aligned place in one).
Result<ContentFacts> check_content(std::span<const std::byte> motion, const std::string& motion_name,
                                   std::span<const std::byte> map, const std::string& map_name,
                                   ContentWindows windows = {});
// The poster is only drawn: it must be a PNG (signature), nothing more is checked here.
Status check_poster(std::span<const std::byte> png, const std::string& name);
// DIR/motion.blob, DIR/map.blob (mapped), and DIR/poster.png when present. The blobs' pages
// are handed back as the checks go (a ResidentWindow each): the resident set stays a few MiB
// whatever the blobs' size, so the installer's memory is bounded.
Result<ContentFacts> check_content_dir(const std::filesystem::path& dir);

}  // namespace kiosk::update
