// Counting heap allocations: the project's one replacement of the global operator new (every
// form, incl. nothrow and aligned). Programs and tests link it as $<TARGET_OBJECTS:kiosk_alloc_counter>.
// Two ways to count:
//  - per thread: the allocations a thread makes while it is inside a counted region (the tick
//    thread during a tick; worker threads such as speech and tracking may allocate, the tick may not);
//  - process-wide: every thread's allocations while count_all_threads(true), except threads that
//    called exclude_this_thread() (a test's emulated device, which is not the code under test).
// The appliance's report and the tests read count().
#pragma once

#include <cstdint>

namespace kiosk::firmware::alloc_counter {

// Marks the calling thread as inside (or outside) a tick.
void set_counting(bool on);
// Counts every thread's allocations (but excluded threads') while on.
void count_all_threads(bool on);
// This thread's allocations are never counted (for test fixtures' own threads).
void exclude_this_thread();
// Allocations counted so far.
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
