#include "core/resident_window.hpp"

#include <sys/mman.h>
#include <unistd.h>

namespace kiosk {

ResidentWindow::ResidentWindow(std::span<const std::byte> mapping, std::size_t window_bytes)
    : mapping_(mapping), window_bytes_(window_bytes) {}

void ResidentWindow::release() {
  read_since_release_ = 0;
  if (mapping_.empty()) return;
  // madvise wants a page-aligned start; a mapping starts on a page, a span into one may not.
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(mapping_.data()) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(mapping_.data() + mapping_.size());
  // Advice only: should it fail, the pages simply stay (more memory, the same bytes).
  (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
  ++releases_;
}

}  // namespace kiosk
