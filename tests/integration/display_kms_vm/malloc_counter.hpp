// C heap allocations of the whole process while counting (see malloc_counter.cpp).
#pragma once

namespace kiosk::vmtest {

void count_mallocs(bool on);  // for the calling thread
long malloc_count();

}  // namespace kiosk::vmtest
