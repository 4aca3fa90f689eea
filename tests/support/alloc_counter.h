// Counts heap allocations while a guard is armed, to prove that a 1 kHz path does not allocate.
// Eigen allocates through std::malloc, not operator new, so the counter interposes the C
// allocator (malloc, calloc, realloc, aligned allocations) as well as operator new. Link
// alloc_counter.cpp into a test executable once (CMake target fictel_test_alloc_counter); it then
// counts every allocation of that process.
#pragma once

#include <cstddef>

namespace fictel::testing {

/// Allocations counted while any guard was armed, since the start of the process.
std::size_t allocationCount();
/// Every allocation the calling thread has made since it started, armed or not: for a loop whose
/// process has other threads that allocate (a transport's I/O threads).
std::size_t threadAllocationCount();

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;
  /// Allocations since this guard was armed.
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace fictel::testing
