#include "alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<int> g_armed{0};
std::atomic<std::size_t> g_count{0};

void* countedAlloc(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed) > 0) g_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return countedAlloc(size);
}
void* operator new[](std::size_t size) {
  return countedAlloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace fictel::testing {

std::size_t allocationCount() {
  return g_count.load();
}

AllocationGuard::AllocationGuard() : start_(g_count.load()) {
  g_armed.fetch_add(1);
}
AllocationGuard::~AllocationGuard() {
  g_armed.fetch_sub(1);
}
std::size_t AllocationGuard::count() const {
  return g_count.load() - start_;
}

}  // namespace fictel::testing
