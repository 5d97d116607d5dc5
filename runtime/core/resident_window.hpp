// Bounded residency for one pass over a large read-only mapping (hashing and validating a blob
// in the installer). Each page a scan reads stays in the process's resident set until the
// mapping goes, so validating a 256 MB blob would make the process 256 MB large. A scan that
// is given a ResidentWindow reports how many bytes it has read (advance()); each time
// `window_bytes` more have been read, the whole mapping is handed back to the kernel
// (madvise MADV_DONTNEED). For a private mapping that is never written, the pages stay in the
// page cache and a later read faults the same bytes in again, so the readers need no change but
// these reports, and the resident set stays near `window_bytes` per mapping.
// A default-constructed window does nothing: the runtime keeps the pages of content it plays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace kiosk {

class ResidentWindow {
 public:
  static constexpr std::size_t kDefaultWindowBytes = std::size_t{2} << 20;

  ResidentWindow() = default;
  explicit ResidentWindow(std::span<const std::byte> mapping, std::size_t window_bytes = kDefaultWindowBytes);

  // `bytes` more of the mapping were read since the last call.
  void advance(std::size_t bytes) {
    if (mapping_.empty()) return;
    read_since_release_ += bytes;
    if (read_since_release_ >= window_bytes_) release();
  }
  // Hands every page of the mapping back now (nothing happens for a default window).
  void release();
  std::uint64_t releases() const { return releases_; }

 private:
  std::span<const std::byte> mapping_;
  std::size_t window_bytes_ = 0;
  std::size_t read_since_release_ = 0;
  std::uint64_t releases_ = 0;
};

// For readers that take an optional window: nullptr means keep every page.
inline void advance(ResidentWindow* window, std::size_t bytes) {
  if (window != nullptr) window->advance(bytes);
}

}  // namespace kiosk
