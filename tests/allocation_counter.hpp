#pragma once
// Counts every heap allocation of the test process while `counting` is on
// (`allocations`, and the bytes asked for in `allocated_bytes`);
// with `countOnlyThisThread()` called, only that thread's (the process's other
// threads, e.g. DDS's own, keep allocating as they please).
// malloc is wrapped too: Eigen allocates with malloc, not operator new.
// Include it in exactly one translation unit of a test executable.
#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
std::atomic<long> allocated_bytes{0};
std::atomic<bool> one_thread{false};
std::atomic<pthread_t> counted_thread{};

[[maybe_unused]] void countOnlyThisThread() {
  counted_thread = pthread_self();
  one_thread = true;
}

inline void countAllocation(size_t bytes) {
  if (counting && (!one_thread || pthread_equal(pthread_self(), counted_thread.load()))) {
    ++allocations;
    allocated_bytes += static_cast<long>(bytes);
  }
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer owns malloc and operator new: count through its allocation
// hook instead of replacing them.
// (Declared here: GCC ships the runtime, not the header.)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, size_t),
                                                          void (*free_hook)(const volatile void*));
namespace {
void onAllocation(const volatile void*, size_t size) { countAllocation(size); }
void onRelease(const volatile void*) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(onAllocation, onRelease);
}  // namespace
#else
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);
extern "C" {
void* malloc(size_t size) {
  countAllocation(size);
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  countAllocation(n * size);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  countAllocation(size);
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  countAllocation(size);
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
void* aligned_alloc(size_t alignment, size_t size) {
  countAllocation(size);
  return __libc_memalign(alignment, size);
}
}
void* operator new(size_t size) {
  countAllocation(size);
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
// The pairs below free what __libc_malloc returned; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

#endif
