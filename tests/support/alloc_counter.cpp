#include "alloc_counter.h"

#include <atomic>
#include <cerrno>
#include <new>

namespace {
std::atomic<int> g_armed{0};
std::atomic<std::size_t> g_count{0};
// Every allocation of the calling thread (the executable's static TLS: touching it never allocates).
thread_local std::size_t t_count = 0;

inline void note() {
  ++t_count;
  if (g_armed.load(std::memory_order_relaxed) > 0) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (scripts/debug_check.sh) the allocator is ASan's: interposing malloc here
// would hand its pointers to glibc. ASan calls a hook on every allocation, new included, instead.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*,
                                                                  std::size_t),
                                                         void (*)(const volatile void*));
namespace {
void onMalloc(const volatile void*, std::size_t) {
  note();
}
void onFree(const volatile void*) {}
[[maybe_unused]] const int g_hooks = __sanitizer_install_malloc_and_free_hooks(&onMalloc, &onFree);
}  // namespace
#else
// glibc's own entry points; defining malloc & co. in the executable interposes them process-wide.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t align, std::size_t size) {
  note();
  return __libc_memalign(align, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  note();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  note();
  *out = __libc_memalign(align, size);
  return *out != nullptr ? 0 : ENOMEM;
}
void free(void* p) {
  __libc_free(p);
}
}

// operator new goes straight to glibc so that one allocation is counted once, not twice.
void* operator new(std::size_t size) {
  note();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
#endif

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

namespace fictel::testing {

std::size_t threadAllocationCount() {
  return t_count;
}

}  // namespace fictel::testing
