// Counts every C heap allocation of the process (Mesa, libdrm, libgbm included) while a
// thread has counting on: malloc/calloc/realloc defined in the executable interpose the ones
// of every shared library, and forward to glibc's own entry points.
#include "malloc_counter.hpp"

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}

namespace kiosk::vmtest {
namespace {
std::atomic<long> g_count{0};
thread_local bool t_counting = false;
}  // namespace

void count_mallocs(bool on) { t_counting = on; }
long malloc_count() { return g_count.load(); }
inline void note() {
  if (t_counting) g_count.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace kiosk::vmtest

extern "C" {
void* malloc(std::size_t size) {
  kiosk::vmtest::note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  kiosk::vmtest::note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  kiosk::vmtest::note();
  return __libc_realloc(p, size);
}
}
