#include "core/allocations.h"

#include <cstdlib>
#include <new>

namespace {
uint64_t g_allocations = 0;  // the render thread is the only one that allocates
}

namespace easel {
uint64_t allocation_count() { return g_allocations; }
}  // namespace easel

// Built with -fno-exceptions: an allocation that fails aborts, as std's would.
void* operator new(size_t size) {
  ++g_allocations;
  void* p = std::malloc(size ? size : 1);
  if (!p) std::abort();
  return p;
}
void* operator new[](size_t size) { return operator new(size); }
// The nothrow forms too: left to the runtime, they would allocate in a way that the
// replaced delete below does not free (AddressSanitizer reports the mismatch).
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept { return operator new(size, std::nothrow); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
