// Counting heap allocations inside ticks: the global operator new of the programs that link
// alloc_counter.cpp counts the allocations made on a thread while it is inside a counted
// region (the tick thread during a tick). Worker threads (speech, tracking) are not counted:
// they may allocate, the tick may not. The appliance's report and the tests read the count.
#pragma once

#include <cstdint>

namespace kiosk::firmware::alloc_counter {

// Marks the calling thread as inside (or outside) a tick.
void set_counting(bool on);
// Allocations made by counting threads so far.
std::uint64_t count();
// Whether this program's operator new is the counting one (linked in).
bool installed();
// Called on each counted allocation (a breakpoint target for finding the caller).
void counted_allocation();

// RAII: counts the allocations of this thread for the scope's lifetime.
class CountedScope {
 public:
  CountedScope() { set_counting(true); }
  ~CountedScope() { set_counting(false); }
  CountedScope(const CountedScope&) = delete;
  CountedScope& operator=(const CountedScope&) = delete;
};

}  // namespace kiosk::firmware::alloc_counter
