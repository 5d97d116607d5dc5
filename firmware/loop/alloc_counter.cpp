// Replaces the global operator new/delete (every form) with malloc-backed ones that count the
// allocations that alloc_counter.hpp says are counted. Linked into the appliance and the tests
// that count allocations.
#include "firmware/loop/alloc_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace kiosk::firmware::alloc_counter {
namespace {

std::atomic<std::uint64_t> g_count{0};
std::atomic<bool> g_all_threads{false};
thread_local bool t_counting = false;
thread_local bool t_excluded = false;

bool counts_this_allocation() {
  if (t_excluded) return false;
  return t_counting || g_all_threads.load(std::memory_order_relaxed);
}

}  // namespace

// Called for every counted allocation: a place for a debugger breakpoint
// (gdb -ex 'break kiosk::firmware::alloc_counter::counted_allocation') to find who allocates.
[[gnu::noinline]] void counted_allocation() { asm volatile(""); }

namespace {

void* allocate(std::size_t size, std::size_t alignment) {
  if (counts_this_allocation()) {
    g_count.fetch_add(1, std::memory_order_relaxed);
    counted_allocation();
  }
  if (size == 0) size = 1;
  void* p = alignment > alignof(std::max_align_t)
                ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                : std::malloc(size);
  return p;
}

}  // namespace

void set_counting(bool on) { t_counting = on; }
void count_all_threads(bool on) { g_all_threads.store(on, std::memory_order_relaxed); }
void exclude_this_thread() { t_excluded = true; }
std::uint64_t count() { return g_count.load(std::memory_order_relaxed); }
bool installed() { return true; }

}  // namespace kiosk::firmware::alloc_counter

using kiosk::firmware::alloc_counter::allocate;

void* operator new(std::size_t size) {
  if (void* p = allocate(size, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = allocate(size, 0)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t a) {
  if (void* p = allocate(size, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t a) {
  if (void* p = allocate(size, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size, 0); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size, 0); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
