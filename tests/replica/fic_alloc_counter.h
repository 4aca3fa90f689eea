// Heap allocations made by the calling thread since start (the test binary replaces the global
// operator new in fic_alloc_counter.cpp).
#pragma once

namespace fictel::replica::test {
long allocationCount();
}  // namespace fictel::replica::test
