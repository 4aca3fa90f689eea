// Counts heap allocations made through operator new while a scope is armed, to prove that a 1 kHz
// path does not allocate. The replacement operators live in alloc_counter.cpp (link it once).
#pragma once

#include <cstddef>

namespace fictel::testing {

/// Number of operator-new calls while armed.
std::size_t allocationCount();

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
